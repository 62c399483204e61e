// Energy: E on the constraints, and the power balance dE/dt = q_N_dot . Q_N
// along any motion of eq. 4.4, with dE/dt from autodiff of eq. 3.8 itself.
#include <catch2/catch.hpp>

#include "coopdyn/coopdyn.hpp"
#include "support/autodiff.hpp"
#include "support/random_model.hpp"
#include "support/tolerance.hpp"
#include "support/test_scalars.hpp"

using namespace coopdyn;
using coopdyn_test::RandomModel;
using coopdyn_test::TimeAD;

TEMPLATE_TEST_CASE("E on the constraints equals eq. 3.8 at q_dot = D q_N_dot", "[energy]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd(51);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const ParametersT<S> p = rnd.parameters().cast<S>();
    const ConfigurationT<S> q = rnd.configuration().cast<S>();
    const WheelVectorT<S> u = rnd.wheelSpeeds().cast<S>();
    const S E = kineticEnergy(p, q, generalizedVelocity(p, q, u));
    worst = std::max(worst, static_cast<double>(std::abs(projectedKineticEnergy(p, q, u) - E) / E));
  }
  INFO("largest relative error " << worst);
  CHECK(worst < coopdyn_test::Tolerance<S>::relative);
}

TEST_CASE("dE/dt equals the power of Q_N along any motion (autodiff of eq. 3.8)", "[energy][autodiff]") {
  RandomModel rnd(52);
  double worstBalance = 0.0, worstRate = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const WheelVector u = rnd.wheelSpeeds(), tau = rnd.torques();
    const WheelVector a = forwardDynamics(p, q, u, tau);
    const Configuration qd = generalizedVelocity(p, q, u);
    // E(q(t), D(q(t)) u(t)) with q_dot = D u and u_dot = a.
    const ParametersT<TimeAD> pt = p.cast<TimeAD>();
    const ConfigurationT<TimeAD> q_t = coopdyn_test::alongTime<9>(q, qd);
    const WheelVectorT<TimeAD> u_t = coopdyn_test::alongTime<4>(u, a);
    const TimeAD E = kineticEnergy(pt, q_t, generalizedVelocity(pt, q_t, u_t));
    const double dEdt = E.derivatives()(0);
    const double power = torquePower(u, tau) + resistancePower(p, u);
    const double scale = std::abs(torquePower(u, tau)) + std::abs(resistancePower(p, u));
    worstBalance = std::max(worstBalance, std::abs(dEdt - power) / scale);
    worstRate = std::max(worstRate, std::abs(kineticEnergyRate(p, q, u, a) - dEdt) / scale);
  }
  INFO("power balance: " << worstBalance << ", kineticEnergyRate: " << worstRate);
  CHECK(worstBalance < 1e-10);
  CHECK(worstRate < 1e-10);
}

TEST_CASE("rolling resistance only dissipates", "[energy][resistance]") {
  RandomModel rnd(53);
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const WheelVector u = rnd.wheelSpeeds();
    REQUIRE(resistancePower(p, u) <= 0.0);
    REQUIRE(resistancePower(p, u, 0.1) <= 0.0);
  }
  const Parameters p = Parameters::defaults();
  CHECK(resistancePower(p, WheelVector::Constant(2.0).eval()) == Approx(-8.0 * p.N(0) * p.f(0)));
}
