// Linearisation of x_dot = f(x, tau) for every registered model: automatic
// differentiation against central differences, f against the model's own
// members, and the blocks that have closed forms (the paper's D and M_N^-1).
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "coopdyn/control/linearization.hpp"
#include "coopdyn/models/registry.hpp"
#include "coopdyn/paper/forward_dynamics.hpp"
#include "coopdyn/paper/kinematics.hpp"
#include "support/control_inputs.hpp"
#include "support/generic_products.hpp"
#include "support/random_model.hpp"
#include "support/tolerance.hpp"

using namespace coopdyn;
using coopdyn_test::RandomModel;
using coopdyn_test::widthOptions;

namespace {

template <typename Model>
StateVectorT<Model> randomState(RandomModel& rng, const Parameters& p) {
  constexpr int kQ = ModelTraits<Model>::kNumCoordinates;
  StateVectorT<Model> x;
  x.template head<9>() = rng.configuration();
  // Headings within 60 degrees of the beam's: away from the pinned beam's
  // perpendicular set, where its forward solution is ill-conditioned.
  x(kBeta1) = x(kPhi) + rng.uniform(-1.0, 1.0);
  x(kBeta2) = x(kPhi) + rng.uniform(-1.0, 1.0);
  for (int i = 9; i < kQ; ++i) x(i) = p.l * rng.uniform(0.8, 1.2);
  // Wheel speeds away from zero so the exact sign is differentiable.
  x.template tail<4>() = rng.vector4(0.2, 20.0).cwiseProduct(rng.vector4(-1.0, 1.0).cwiseSign());
  return x;
}

// Central differences, the independent reference, at step cbrt(eps) max(1, |x_i|):
// the step that balances their h^2 truncation against eps / h round-off
// (about 1e-10 to 1e-8 relative here; sqrt(eps) left 1e-6).
template <typename Model>
void centralDifferences(const Model& model, const StateVectorT<Model>& x, const WheelVector& tau,
                        const typename ModelTraits<Model>::Options& options, StateMatrixT<Model>& A,
                        InputMatrixT<Model>& B) {
  const double eps = std::cbrt(std::numeric_limits<double>::epsilon());
  for (int j = 0; j < x.size(); ++j) {
    const double h = eps * std::max(1.0, std::abs(x(j)));
    StateVectorT<Model> xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    A.col(j) =
        (stateDerivative(model, xp, tau, options) - stateDerivative(model, xm, tau, options)) / (2 * h);
  }
  for (int j = 0; j < kNumWheels; ++j) {
    const double h = eps * std::max(1.0, std::abs(tau(j)));
    WheelVector tp = tau, tm = tau;
    tp(j) += h;
    tm(j) -= h;
    B.col(j) = (stateDerivative(model, x, tp, options) - stateDerivative(model, x, tm, options)) / (2 * h);
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("f(x, tau) is (generalizedVelocity(), forwardDynamics())", "[linearization]",
                        RegisteredModels) {
  using Model = TestType;
  constexpr int kQ = ModelTraits<Model>::kNumCoordinates;
  RandomModel rng(31);
  const Parameters p = rng.parameters();
  const Model model(p);
  const StateVectorT<Model> x = randomState<Model>(rng, p);
  const WheelVector tau = rng.torques();
  const auto options = widthOptions<Model>(0.05);
  const auto s =
      model.at(Eigen::Matrix<double, kQ, 1>(x.template head<kQ>()), WheelVector(x.template tail<4>()));
  const StateVectorT<Model> f = stateDerivative(model, x, tau, options);
  CHECK(f.template head<kQ>() == s.generalizedVelocity());
  CHECK(f.template tail<4>() == s.forwardDynamics(tau, options));
  CHECK(coopdyn_test::relativeError(linearizeDynamics(model, x, tau, options).f, f) < 1e-15);
}

TEMPLATE_LIST_TEST_CASE("autodiff A and B agree with central differences", "[linearization]",
                        RegisteredModels) {
  using Model = TestType;
  RandomModel rng(32);
  double worstA = 0.0, worstB = 0.0, worstAffine = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Parameters p = rng.parameters();
    const Model model(p);
    const StateVectorT<Model> x = randomState<Model>(rng, p);
    const WheelVector tau = rng.torques();
    // Exact sign, and a width small enough that tanh's slope matters but a
    // central difference of step 6e-6 still resolves it.
    const auto options = widthOptions<Model>((k % 2 == 0) ? 0.0 : rng.uniform(0.5, 5.0));
    const LinearizationT<Model> lin = linearizeDynamics(model, x, tau, options);
    StateMatrixT<Model> A;
    InputMatrixT<Model> B;
    centralDifferences(model, x, tau, options, A, B);
    worstA = std::max(worstA, (lin.A - A).norm() / A.norm());
    worstB = std::max(worstB, (lin.B - B).norm() / B.norm());
    // Every model's forward dynamics is affine in tau: a finite torque step is B exactly.
    const WheelVector d = rng.torques();
    const StateVectorT<Model> step = stateDerivative(model, x, WheelVector(tau + d), options) - lin.f;
    worstAffine = std::max(worstAffine, (step - lin.B * d).norm() / step.norm());
  }
  INFO("worst relative error: A " << worstA << ", B " << worstB << ", affine step " << worstAffine);
  CHECK(worstA < 1e-7);
  CHECK(worstB < 1e-7);
  CHECK(worstAffine < 1e-9);
}

TEMPLATE_LIST_TEST_CASE("the linearisation sees none of x_M, y_M and the wheel angles", "[linearization]",
                        RegisteredModels) {
  using Model = TestType;
  RandomModel rng(34);
  const Parameters p = rng.parameters();
  const Model model(p);
  const StateVectorT<Model> x = randomState<Model>(rng, p);
  const LinearizationT<Model> lin = linearizeDynamics(model, x, rng.torques());
  for (int c : {kXM, kYM, kAlpha11, kAlpha21, kAlpha12, kAlpha22}) CHECK(lin.A.col(c).isZero(0.0));
  // The torques act on accelerations only.
  CHECK(lin.B.template topRows<ModelTraits<Model>::kNumCoordinates>().isZero(0.0));
}

TEST_CASE("the paper's A and B have its closed-form blocks", "[linearization]") {
  RandomModel rng(33);
  const Parameters p = rng.parameters();
  const PaperModel model(p);
  const StateVectorT<PaperModel> x = randomState<PaperModel>(rng, p);
  const WheelVector tau = rng.torques();
  const LinearizationT<PaperModel> lin = linearizeDynamics(model, x, tau);
  const Configuration q = x.head<9>();
  // q_dot = D(q) q_N_dot: d q_dot / d q_N_dot = D, exactly.
  CHECK((lin.A.block<9, 4>(0, 9) - kinematicMatrix(p, q)).cwiseAbs().maxCoeff() < 1e-15);
  // The torques act through M_N^-1 (Q_N = tau - N f sign).
  const WheelMatrix MinvRef = generic::projectedMassMatrix(p, q).inverse();
  CHECK(coopdyn_test::relativeError(lin.B.bottomRows<4>(), MinvRef) < 1e-12);
}
