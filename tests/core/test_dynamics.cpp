// Dynamics in generalised coordinates, against automatic differentiation of
// the kinetic energy E of eq. 3.8 itself (not of the closed forms).
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>

#include "coopdyn/core/generalized_dynamics.hpp"
#include "coopdyn/paper/kinematics.hpp"
#include "support/autodiff.hpp"
#include "support/lagrange.hpp"
#include "support/random_model.hpp"
#include "support/tolerance.hpp"
#include "support/test_scalars.hpp"

using namespace coopdyn;
using coopdyn_test::Grad9AD;
using coopdyn_test::RandomModel;
using coopdyn_test::relativeError;
using coopdyn_test::TimeAD;

namespace {

// Random generalised velocity, on or off the constraints.
Configuration randomVelocity(RandomModel& rnd) {
  Configuration v;
  for (int i = 0; i < 9; ++i) v(i) = rnd.uniform(-3.0, 3.0);
  return v;
}

}  // namespace

TEST_CASE("M is the Hessian of E in q_dot (autodiff of eq. 3.8)", "[dynamics][autodiff]") {
  RandomModel rnd(21);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const ParametersT<Grad9AD> pa = p.cast<Grad9AD>();
    // E is quadratic in q_dot, so its gradient at q_dot = e_j is column j of the Hessian.
    GeneralizedMatrix hessian;
    for (int j = 0; j < 9; ++j) {
      const Grad9AD E = kineticEnergy(pa, coopdyn_test::constant9(q),
                                      coopdyn_test::independent9(Configuration::Unit(j)));
      hessian.col(j) = E.derivatives();
    }
    const GeneralizedMatrix M = massMatrix(p, q);
    worst = std::max(worst, relativeError(M, hessian));
    REQUIRE((M - M.transpose()).norm() == 0.0);
  }
  INFO("largest relative error " << worst);
  CHECK(worst < 1e-14);
}

TEST_CASE("E = q_dot^T M q_dot / 2 for any q_dot", "[dynamics]") {
  RandomModel rnd(22);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const Configuration v = randomVelocity(rnd);
    const double E = kineticEnergy(p, q, v);
    worst = std::max(worst, std::abs(E - v.dot(massMatrix(p, q) * v) / 2) / std::abs(E));
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("M q_ddot + C q_dot = d/dt(dE/dq_dot) - dE/dq (Lagrange, eq. 3.1, nested autodiff of E)",
          "[dynamics][autodiff]") {
  RandomModel rnd(23);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const Configuration qd = randomVelocity(rnd);
    const Configuration qdd = randomVelocity(rnd);

    const Configuration lagrange = coopdyn_test::lagrangeEquations(p, q, qd, qdd);

    const Configuration closed = massMatrix(p, q) * qdd + coriolisMatrix(p, q, qd) * qd;
    worst = std::max(worst, relativeError(closed, lagrange));
  }
  INFO("largest relative error " << worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("M_dot - 2 C is skew-symmetric (M_dot by autodiff along q_dot)", "[dynamics][autodiff]") {
  RandomModel rnd(24);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const Configuration qd = randomVelocity(rnd);
    const GeneralizedMatrixT<TimeAD> M_t = massMatrix(p.cast<TimeAD>(), coopdyn_test::alongTime<9>(q, qd));
    const GeneralizedMatrix S = coopdyn_test::timeDerivative(M_t) - 2 * coriolisMatrix(p, q, qd);
    worst = std::max(worst, static_cast<double>((S + S.transpose()).norm() / S.norm()));
  }
  INFO("largest ||S + S^T|| / ||S|| = " << worst);
  CHECK(worst < 1e-14);
}

TEMPLATE_TEST_CASE("M is symmetric positive definite for valid parameters", "[dynamics]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd(25);
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const ParametersT<S> p = rnd.parameters().cast<S>();
    const GeneralizedMatrixT<S> M = massMatrix(p, rnd.configuration().cast<S>());
    REQUIRE((M - M.transpose()).norm() == S(0));
    REQUIRE(Eigen::LLT<GeneralizedMatrixT<S>>(M).info() == Eigen::Success);
  }
}
