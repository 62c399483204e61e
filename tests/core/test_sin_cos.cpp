// sinCos (core/sin_cos.hpp) for double: the table-and-polynomial sin and cos
// the closed forms use, bounded against std::sin and std::cos.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "coopdyn/core/sin_cos.hpp"
#include "support/random_model.hpp"

namespace {

constexpr double kUlpOfOne = std::numeric_limits<double>::epsilon();

// The largest |sinCos - std| (absolute) over the angles.
template <typename Angles>
double worstError(const Angles& angles) {
  double worst = 0.0;
  for (const double x : angles) {
    double s = 0.0, c = 0.0;
    coopdyn::sinCos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  return worst;
}

}  // namespace

TEST_CASE("sinCos agrees with std::sin and std::cos to 2 ulp of 1 (absolute)", "[sincos]") {
  std::mt19937_64 rng(coopdyn_test::kSeed);
  std::vector<double> angles;
  // Where the model's angles live (phi - beta_j, beta_j, a few turns), near
  // zero, and out to the limit of the table's reduction (4.9e4 rad).
  for (const double range : {4.0, 40.0, 1e-6, 4.9e4}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int k = 0; k < 20 * coopdyn_test::kSamples; ++k) angles.push_back(u(rng));
  }
  // Multiples of the table's step and of pi/2 and their neighbours, where the
  // reduced angle is (nearly) zero and the table entries are used alone.
  for (int k = -2000; k <= 2000; ++k) {
    const double x = k * (2.0 * M_PI / 128.0);
    angles.push_back(x);
    angles.push_back(std::nextafter(x, 1e300));
    angles.push_back(std::nextafter(x, -1e300));
    angles.push_back(x + M_PI / 256.0);  // the reduced angle's largest magnitude
  }
  const double worst = worstError(angles);
  INFO("largest error " << worst << " = " << worst / kUlpOfOne << " ulp of 1 over " << angles.size() << " angles");
  CHECK(worst <= 2.0 * kUlpOfOne);
}

TEST_CASE("sinCos keeps sin's relative accuracy near zero", "[sincos]") {
  for (const double x : {1e-300, -1e-20, 1e-10, 3e-8, -2e-4}) {
    double s = 0.0, c = 0.0;
    coopdyn::sinCos(x, s, c);
    INFO("x = " << x);
    CHECK(std::abs(s - std::sin(x)) <= 2.0 * kUlpOfOne * std::abs(std::sin(x)));
    CHECK(std::abs(c - std::cos(x)) <= kUlpOfOne);
  }
}

TEST_CASE("sinCos beyond the table's range, at infinity and NaN is std::sin and std::cos", "[sincos]") {
  for (const double x : {4.9e4 + 1.0, -1e6, 1e22, std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()}) {
    double s = 0.0, c = 0.0;
    coopdyn::sinCos(x, s, c);
    INFO("x = " << x);
    if (std::isfinite(x)) {
      CHECK(s == std::sin(x));
      CHECK(c == std::cos(x));
    } else {
      CHECK(std::isnan(s));
      CHECK(std::isnan(c));
    }
  }
}

TEST_CASE("the error check can fail: a one-ulp-of-the-step error in the reduction is seen", "[sincos]") {
  // Control experiment: the same bound applied to sin and cos of x shifted by
  // 1e-15 rad (what dropping the third part of the step would cost at
  // |n| ~ 1e6) is exceeded.
  std::vector<double> angles;
  std::mt19937_64 rng(coopdyn_test::kSeed);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double x = u(rng);
    worst = std::max(worst, std::abs(std::sin(x + 1e-15) - std::sin(x)));
  }
  CHECK(worst > 2.0 * kUlpOfOne);
}

TEST_CASE("sinCos2 gives two sinCos calls' values, bit for bit, also when one angle is out of range", "[sincos]") {
  std::mt19937_64 rng(coopdyn_test::kSeed + 1);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  int differences = 0;
  for (int k = 0; k < 10 * coopdyn_test::kSamples; ++k) {
    const double x0 = u(rng), x1 = (k % 100 == 0) ? 1e7 * u(rng) : u(rng);
    double s0, c0, s1, c1, t0, d0, t1, d1;
    coopdyn::sinCos2(x0, x1, s0, c0, s1, c1);
    coopdyn::sinCos(x0, t0, d0);
    coopdyn::sinCos(x1, t1, d1);
    differences += (s0 != t0) + (c0 != d0) + (s1 != t1) + (c1 != d1);
  }
  CHECK(differences == 0);
}
