// Kinematics: J D = 0, q_dot = D q_N_dot, D_dot against automatic
// differentiation of D, and the invariants of docs/model.md.
#include <catch2/catch.hpp>

#include "coopdyn/paper/kinematics.hpp"
#include "support/autodiff.hpp"
#include "support/random_model.hpp"
#include "support/tolerance.hpp"
#include "support/test_scalars.hpp"

using namespace coopdyn;
using coopdyn_test::RandomModel;
using coopdyn_test::relativeError;

TEMPLATE_TEST_CASE("J D = 0 at random states and parameters", "[kinematics]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd;
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const ParametersT<S> p = rnd.parameters().cast<S>();
    const ConfigurationT<S> q = rnd.configuration().cast<S>();
    const KinematicMatrixT<S> D = kinematicMatrix(p, q);
    const ConstraintJacobianT<S> J = constraintJacobian(p, q);
    // Scale: each product term is at most |J_ik| |D_kj|.
    const double scale = static_cast<double>((J.cwiseAbs() * D.cwiseAbs()).maxCoeff());
    worst = std::max(worst, static_cast<double>((J * D).cwiseAbs().maxCoeff()) / scale);
  }
  INFO("largest |J D| / scale = " << worst);
  CHECK(worst < coopdyn_test::Tolerance<S>::relative);
}

TEMPLATE_TEST_CASE("q_dot from generalizedVelocity equals D q_N_dot and satisfies J q_dot = 0",
                   "[kinematics]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd(7);
  double worstD = 0.0, worstResidual = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const ParametersT<S> p = rnd.parameters().cast<S>();
    const ConfigurationT<S> q = rnd.configuration().cast<S>();
    const WheelVectorT<S> u = rnd.wheelSpeeds().cast<S>();
    const ConfigurationT<S> qd = generalizedVelocity(p, q, u);
    const ConfigurationT<S> Du = kinematicMatrix(p, q) * u;
    worstD = std::max(worstD, relativeError(qd, Du));
    worstResidual = std::max(worstResidual, static_cast<double>(constraintResidual(p, q, qd).norm() / qd.norm()));
  }
  INFO("D u: " << worstD << ", residual: " << worstResidual);
  CHECK(worstD < coopdyn_test::Tolerance<S>::relative);
  CHECK(worstResidual < coopdyn_test::Tolerance<S>::relative);
}

TEST_CASE("the residual of a velocity off the constraints is J q_dot and is non-zero", "[kinematics]") {
  const Parameters p = Parameters::defaults();
  RandomModel rnd(8);
  const Configuration q = rnd.configuration();
  Configuration qd = generalizedVelocity(p, q, rnd.wheelSpeeds());
  qd(kPhi) += 0.1;  // the beam turns 0.1 rad/s faster than the robots allow
  const ConstraintVector res = constraintResidual(p, q, qd);
  CHECK(res(2) == Approx(0.1).epsilon(1e-12));
  CHECK(res.cwiseAbs().maxCoeff() == Approx(0.1).epsilon(1e-12));
}

TEST_CASE("D_dot equals the time derivative of D along q_dot = D q_N_dot (autodiff)", "[kinematics][autodiff]") {
  using coopdyn_test::TimeAD;
  RandomModel rnd(9);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const WheelVector u = rnd.wheelSpeeds();
    const Configuration qd = generalizedVelocity(p, q, u);
    const KinematicMatrixT<TimeAD> D_t = kinematicMatrix(p.cast<TimeAD>(), coopdyn_test::alongTime<9>(q, qd));
    const KinematicMatrix Dd = kinematicMatrixDerivative(p, q, u);
    worst = std::max(worst, relativeError(Dd, coopdyn_test::timeDerivative(D_t)));
  }
  INFO("largest relative error " << worst);
  CHECK(worst < 1e-14);
}

TEST_CASE("D_dot matches a central difference of D at step sqrt(eps)", "[kinematics]") {
  RandomModel rnd(10);
  const double h = std::sqrt(std::numeric_limits<double>::epsilon());
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const WheelVector u = rnd.wheelSpeeds();
    const Configuration qd = generalizedVelocity(p, q, u);
    const KinematicMatrix fd =
        (kinematicMatrix(p, Configuration(q + h * qd)) - kinematicMatrix(p, Configuration(q - h * qd))) / (2 * h);
    worst = std::max(worst, relativeError(kinematicMatrixDerivative(p, q, u), fd));
  }
  INFO("largest relative error " << worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("phi - (beta_1 + beta_2)/2 and beta_j - r (alpha_1j - alpha_2j)/(2 l1) are invariant",
          "[kinematics][invariants]") {
  // Integrate q_dot = D(q) q_N_dot(t) with RK4 for a smooth random wheel motion
  // and watch the three invariants of docs/model.md.
  RandomModel rnd(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Parameters p = rnd.parameters();
    Configuration q = rnd.configuration();
    const WheelVector a = rnd.vector4(-10, 10), w = rnd.vector4(0.2, 3.0), c = rnd.vector4(-5, 5);
    const auto speeds = [&](double t) {
      WheelVector u;
      for (int i = 0; i < 4; ++i) u(i) = c(i) + a(i) * std::sin(w(i) * t);
      return u;
    };
    const auto invariants = [&](const Configuration& x) {
      Eigen::Vector3d inv;
      inv << x(kPhi) - (x(kBeta1) + x(kBeta2)) / 2,
          x(kBeta1) - p.r * (x(kAlpha11) - x(kAlpha21)) / (2 * p.l1),
          x(kBeta2) - p.r * (x(kAlpha12) - x(kAlpha22)) / (2 * p.l1);
      return inv;
    };
    const Eigen::Vector3d start = invariants(q);
    const double dt = 1e-3;
    double worst = 0.0;
    for (int n = 0; n < 2000; ++n) {
      const double t = n * dt;
      const Configuration k1 = generalizedVelocity(p, q, speeds(t));
      const Configuration k2 = generalizedVelocity(p, Configuration(q + dt / 2 * k1), speeds(t + dt / 2));
      const Configuration k3 = generalizedVelocity(p, Configuration(q + dt / 2 * k2), speeds(t + dt / 2));
      const Configuration k4 = generalizedVelocity(p, Configuration(q + dt * k3), speeds(t + dt));
      q += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      worst = std::max(worst, (invariants(q) - start).cwiseAbs().maxCoeff());
    }
    // The wheels turn by up to ~60 rad: rounding of q dominates, the invariants hold to ~1e-13.
    CHECK(worst < 1e-11);
  }
}
