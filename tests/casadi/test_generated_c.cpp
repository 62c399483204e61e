// The generated C of every model's functions (tests/casadi/generate_c.cpp,
// at the default parameters and a resistance width of 0.05 rad/s), compiled
// into this test and called through CasADi's C calling convention, against
// the double closed forms and the AutoDiffScalar linearisation; the generated
// C's own sin, cos and tanh (c_math.c) against the C library's.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "casadi/casadi_support.hpp"
#include "models/model_reference.hpp"
#include "support/random_model.hpp"
#include "support/tolerance.hpp"

// CasADi's C calling convention (casadi_int is long long int in generated code).
#define COOPDYN_GENERATED(model, name)                                                                     \
  extern "C" int model##_##name(const double** arg, double** res, long long int* iw, double* w, int mem);  \
  extern "C" int model##_##name##_work(long long int* sz_arg, long long int* sz_res, long long int* sz_iw, \
                                       long long int* sz_w);
#define COOPDYN_GENERATED_MODEL(model) \
  COOPDYN_GENERATED(model, f)          \
  COOPDYN_GENERATED(model, A_B)        \
  COOPDYN_GENERATED(model, f_A_B)      \
  COOPDYN_GENERATED(model, inverse_dynamics)
COOPDYN_GENERATED_MODEL(paper)
COOPDYN_GENERATED_MODEL(pinned)
COOPDYN_GENERATED_MODEL(slot)

namespace {

using Eval = int (*)(const double**, double**, long long int*, double*, int);
using Work = int (*)(long long int*, long long int*, long long int*, long long int*);

// Calls a generated function on the inputs, into outputs of the given sizes.
std::vector<std::vector<double>> call(Eval eval, Work work, const std::vector<std::vector<double>>& in,
                                      const std::vector<int>& out_sizes) {
  long long int n_arg = 0, n_res = 0, n_iw = 0, n_w = 0;
  work(&n_arg, &n_res, &n_iw, &n_w);
  std::vector<const double*> arg(static_cast<std::size_t>(n_arg), nullptr);
  std::vector<double*> res(static_cast<std::size_t>(n_res), nullptr);
  std::vector<long long int> iw(static_cast<std::size_t>(n_iw) + 1);
  std::vector<double> w(static_cast<std::size_t>(n_w) + 1);
  for (std::size_t i = 0; i < in.size(); ++i) arg[i] = in[i].data();
  std::vector<std::vector<double>> out;
  for (int size : out_sizes) out.emplace_back(static_cast<std::size_t>(size), 0.0);
  for (std::size_t i = 0; i < out.size(); ++i) res[i] = out[i].data();
  REQUIRE(eval(arg.data(), res.data(), iw.data(), w.data(), 0) == 0);
  return out;
}

struct Generated {
  Eval f, A_B, f_A_B, inverse;
  Work f_work, A_B_work, f_A_B_work, inverse_work;
};

template <typename Model>
Generated generated();
template <>
Generated generated<coopdyn::PaperModel>() {
  return {paper_f,      paper_A_B,      paper_f_A_B,      paper_inverse_dynamics,
          paper_f_work, paper_A_B_work, paper_f_A_B_work, paper_inverse_dynamics_work};
}
template <>
Generated generated<coopdyn::pinned::PinnedModel>() {
  return {pinned_f,      pinned_A_B,      pinned_f_A_B,      pinned_inverse_dynamics,
          pinned_f_work, pinned_A_B_work, pinned_f_A_B_work, pinned_inverse_dynamics_work};
}
template <>
Generated generated<coopdyn::slot::SlotModel>() {
  return {slot_f,      slot_A_B,      slot_f_A_B,      slot_inverse_dynamics,
          slot_f_work, slot_A_B_work, slot_f_A_B_work, slot_inverse_dynamics_work};
}

std::vector<double> column(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

TEMPLATE_LIST_TEST_CASE("generated C equals the double closed forms and the AutoDiffScalar Jacobians",
                        "[casadi]", coopdyn::RegisteredModels) {
  using Model = TestType;
  using Reference = coopdyn_test::ModelReference<Model>;
  constexpr int nq = coopdyn::ModelTraits<Model>::kNumCoordinates;
  constexpr int nx = nq + coopdyn::kNumWheels;
  constexpr double kWidth = 0.05;  // what generate_c.cpp exports with (ExportOptions' default)
  const coopdyn::Parameters p = coopdyn::Parameters::defaults();
  const Model model(p);
  const Generated c = generated<Model>();
  coopdyn_test::RandomModel rnd(coopdyn_test::kSeed + 23u);
  double f_error = 0, inverse_error = 0, A_error = 0, B_error = 0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    coopdyn::Parameters ignored;
    typename Reference::Configuration q;
    coopdyn::WheelVector qN_dot, qN_ddot;
    Reference::draw(rnd, ignored, q, qN_dot, qN_ddot);
    if constexpr (nq == 10) q(9) = p.l * rnd.uniform(0.7, 1.3);
    const coopdyn::WheelVector tau = rnd.torques();
    Eigen::VectorXd x(nx);
    x << q, qN_dot;
    typename Model::Options o;
    o.resistance_width = kWidth;
    const auto s = model.at(q, qN_dot);
    Eigen::VectorXd f(nx);
    f << s.generalizedVelocity(), s.forwardDynamics(tau, o);
    const auto fc = call(c.f, c.f_work, {column(x), column(tau)}, {nx});
    f_error = std::max(
        f_error, coopdyn_test::relativeError(Eigen::Map<const Eigen::VectorXd>(fc[0].data(), nx), f, 1.0));
    const auto ic = call(c.inverse, c.inverse_work, {column(x), column(qN_ddot)}, {4});
    inverse_error =
        std::max(inverse_error, coopdyn_test::relativeError(Eigen::Map<const Eigen::Vector4d>(ic[0].data()),
                                                            s.inverseDynamics(qN_ddot, o), 1.0));
    // A and B are dense outputs (model_functions.hpp), column-major.
    Eigen::MatrixXd A, B;
    coopdyn_casadi_test::autodiffLinearization<Model>(p, x, tau, kWidth, A, B);
    const auto abc = call(c.A_B, c.A_B_work, {column(x), column(tau)}, {nx * nx, nx * 4});
    A_error = std::max(A_error, coopdyn_test::relativeError(
                                    Eigen::Map<const Eigen::MatrixXd>(abc[0].data(), nx, nx), A, 1.0));
    B_error = std::max(B_error, coopdyn_test::relativeError(
                                    Eigen::Map<const Eigen::MatrixXd>(abc[1].data(), nx, 4), B, 1.0));
    // f_A_B: the three in one function.
    const auto fab = call(c.f_A_B, c.f_A_B_work, {column(x), column(tau)}, {nx, nx * nx, nx * 4});
    f_error = std::max(
        f_error, coopdyn_test::relativeError(Eigen::Map<const Eigen::VectorXd>(fab[0].data(), nx), f, 1.0));
    A_error = std::max(A_error, coopdyn_test::relativeError(
                                    Eigen::Map<const Eigen::MatrixXd>(fab[1].data(), nx, nx), A, 1.0));
    B_error = std::max(B_error, coopdyn_test::relativeError(
                                    Eigen::Map<const Eigen::MatrixXd>(fab[2].data(), nx, 4), B, 1.0));
  }
  WARN(coopdyn::ModelTraits<Model>::kName << " generated C: f " << f_error << ", inverse dynamics "
                                          << inverse_error << ", A " << A_error << ", B " << B_error);
  CHECK(f_error < 1e-12);
  CHECK(inverse_error < 1e-12);
  CHECK(A_error < 1e-10);
  CHECK(B_error < 1e-10);
}

extern "C" double coopdyn_generated_sin(double x);
extern "C" double coopdyn_generated_cos(double x);
extern "C" double coopdyn_generated_tanh(double x);

TEST_CASE("generated C's sin, cos and tanh equal the C library's", "[casadi][generated_c]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-100.0, 100.0), far(-1e6, 1e6), speed(-30.0, 30.0);
  std::vector<double> angles = {
      0.0, -0.0, 1e-300, 3.141592653589793, -1.5707963267948966, 4.9e4, -4.9e4, 4.9000000000000007e4, 1e7};
  for (int i = 0; i < 100000; ++i) angles.push_back(angle(rng));
  for (int i = 0; i < 1000; ++i) angles.push_back(far(rng));
  double sin_cos_error = 0.0;
  for (double x : angles) {
    sin_cos_error = std::max(sin_cos_error, std::abs(coopdyn_generated_sin(x) - std::sin(x)));
    sin_cos_error = std::max(sin_cos_error, std::abs(coopdyn_generated_cos(x) - std::cos(x)));
  }
  // Absolute, 2 ulp of 1 (core/sin_cos.hpp's bound).
  CHECK(sin_cos_error <= 4.5e-16);

  // tanh on both sides of the series' bound (1/16) and of 22, small and large, relative.
  std::vector<double> speeds = {0.0,       1e-300, 1e-20, 1e-8,   0.0624999, 0.0625,
                                0.0625001, 21.999, 22.0,  22.001, 700.0};
  for (int i = 0; i < 100000; ++i) speeds.push_back(speed(rng));
  for (int e = -300; e <= 2; ++e) speeds.push_back(1.2345 * std::pow(10.0, e));
  double tanh_error = 0.0;
  for (double v : speeds) {
    for (double x : {v, -v}) {
      const double reference = std::tanh(x);
      tanh_error = std::max(tanh_error, std::abs(coopdyn_generated_tanh(x) - reference) /
                                            std::max(std::abs(reference), 1e-300));
    }
  }
  CHECK(tanh_error < 2e-15);
  WARN("generated C math: sin/cos absolute error " << sin_cos_error << ", tanh relative error "
                                                   << tanh_error);

  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK(std::isnan(coopdyn_generated_sin(nan)));
  CHECK(std::isnan(coopdyn_generated_cos(inf)));
  CHECK(std::isnan(coopdyn_generated_tanh(nan)));
  CHECK(coopdyn_generated_tanh(inf) == 1.0);
  CHECK(coopdyn_generated_tanh(-inf) == -1.0);
  CHECK(std::signbit(coopdyn_generated_tanh(-0.0)));
}
