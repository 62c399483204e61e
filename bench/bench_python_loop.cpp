// The C++ side of bench/bench_python.py: the loop that PaperModel.inverse_dynamics
// runs for a batch, written as a C++ user writes it (std::vector of fixed-size
// Eigen values, the free function, results stored), timed over the same states.
//
//   bench_python_loop N REPEATS   (prints the best time per state, ns)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "coopdyn/paper.hpp"

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> angle(-7.0, 7.0), speed(-10.0, 10.0), accel(-5.0, 5.0);
  std::vector<coopdyn::Configuration> q(n);
  std::vector<coopdyn::WheelVector> v(n), a(n), tau(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 9; ++k) q[i](k) = angle(rng);
    for (int k = 0; k < 4; ++k) v[i](k) = speed(rng), a[i](k) = accel(rng);
  }
  const coopdyn::Parameters p = coopdyn::Parameters::defaults();
  double best = 1e300, checksum = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const auto begin = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) tau[i] = coopdyn::inverseDynamics(p, q[i], v[i], a[i]);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    best = std::min(best, s);
    checksum += tau[n / 2](0);
  }
  std::printf("%.3f %.17g\n", best / static_cast<double>(n) * 1e9, checksum);
  return 0;
}
