// The internal force and its allocations, the torques from the forces, the
// perpendicular set, and the friction demand (hand cases and definition).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/pinned.hpp"
#include "pinned/pinned_reference.hpp"
#include "support/random_model.hpp"

using namespace coopdyn;
using namespace coopdyn_pinned_test;
using coopdyn_test::RandomModel;

namespace {

pinned::ForcesT<double> forcesAt(const Motion& m, double s) { return pinned::forces(m.p, m.q, m.u, m.a, s); }

WheelVector torquesFromForces(const Motion& m, const pinned::ForcesT<double>& F) {
  return m.p.Iz11 * m.a + m.p.r * F.Fx + rollingResistanceTorque(m.p, m.u);
}

}  // namespace

TEST_CASE("zero internal force: F_1 . e(phi) = F_2 . e(phi); a prescribed s is (F_1 - F_2) . e(phi) / 2",
          "[pinned][forces]") {
  RandomModel rnd(921);
  double worstZero = 0.0, worstPrescribed = 0.0, worstTorques = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const Vec2 ep = e(m.q(kPhi));
    const pinned::ForcesT<double> F0 = forcesAt(m, 0.0);
    const double scale = F0.F1.norm() + F0.F2.norm() + 1e-12;
    worstZero = std::max(worstZero, std::abs((F0.F1 - F0.F2).dot(ep)) / scale);
    const double s = rnd.uniform(-500.0, 500.0);
    const pinned::ForcesT<double> Fs = forcesAt(m, s);
    worstPrescribed = std::max(worstPrescribed, std::abs((Fs.F1 - Fs.F2).dot(ep) / 2 - s) / (scale + std::abs(s)));
    REQUIRE(Fs.internal_force == s);
    // The sum F_1 + F_2 (the beam's momentum rate) does not depend on s.
    REQUIRE((Fs.F1 + Fs.F2 - F0.F1 - F0.F2).norm() <= 1e-12 * (scale + std::abs(s)));
    // tau_ij = Iz11 alpha_ij_ddot + r Fx_ij + N_ij f_ij sign(alpha_ij_dot) are inverseDynamics' torques.
    for (const auto& [alloc, F] :
         {std::make_pair(pinned::Allocation::zeroInternalForce(), F0),
          std::make_pair(pinned::Allocation::prescribedInternalForce(s), Fs)}) {
      worstTorques = std::max(worstTorques, rel(torquesFromForces(m, F), pinned::inverseDynamics(m.p, m.q, m.u, m.a, alloc)));
    }
  }
  INFO("F_1.e - F_2.e " << worstZero << ", prescribed s " << worstPrescribed << ", torques from forces "
                        << worstTorques);
  CHECK(worstZero < 1e-14);
  CHECK(worstPrescribed < 1e-14);
  CHECK(worstTorques < 1e-12);
}

TEST_CASE("minimum-torque allocation minimises |tau| over a scan and against perturbations", "[pinned][forces]") {
  RandomModel rnd(922);
  int checked = 0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const pinned::TorqueFamilyT<double> f = pinned::torqueFamily(m.p, m.q, m.u, m.a);
    const double sMin = f.internalForce(pinned::Allocation::minimumTorque());
    const WheelVector tauMin = pinned::inverseDynamics(m.p, m.q, m.u, m.a, pinned::Allocation::minimumTorque());
    REQUIRE(rel(tauMin, f.torques(sMin)) < 1e-15);
    const double best = tauMin.norm();
    // A scan of +-5 |sMin| + 100 N in 2001 steps, and perturbations of 1e-6 relative.
    const double span = 5.0 * std::abs(sMin) + 100.0;
    double scanBest = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 2000; ++i) scanBest = std::min(scanBest, f.torques(-span + span * i / 1000.0).norm());
    REQUIRE(best <= scanBest * (1.0 + 1e-14));
    const double d = 1e-3 * (std::abs(sMin) + 1.0);
    REQUIRE(best <= f.torques(sMin + d).norm() * (1.0 + 1e-15));
    REQUIRE(best <= f.torques(sMin - d).norm() * (1.0 + 1e-15));
    // Negative control: zero internal force is not the minimum in general.
    if (f.zero_internal.norm() > best * (1 + 1e-6)) ++checked;
  }
  CHECK(checked > coopdyn_test::kSamples / 2);
}

TEST_CASE("on the perpendicular set the internal force needs no torque; the lateral forces carry it",
          "[pinned][forces][perpendicular]") {
  RandomModel rnd(923);
  double worstPer = 0.0, worstTau = 0.0, worstLateral = 0.0, worstFx = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = perpendicularMotion(rnd);
    const pinned::TorqueFamilyT<double> f = pinned::torqueFamily(m.p, m.q, m.u, m.a);
    REQUIRE(f.perpendicular);
    worstPer = std::max(worstPer, f.per_newton.norm() / m.p.r);
    const double s = rnd.uniform(10.0, 1000.0);
    const WheelVector t0 = pinned::inverseDynamics(m.p, m.q, m.u, m.a);
    for (const pinned::Allocation& alloc :
         {pinned::Allocation::prescribedInternalForce(s), pinned::Allocation::prescribedInternalForce(-s),
          pinned::Allocation::minimumTorque()}) {
      worstTau = std::max(worstTau, rel(pinned::inverseDynamics(m.p, m.q, m.u, m.a, alloc), t0));
    }
    REQUIRE(f.internalForce(pinned::Allocation::minimumTorque()) == 0.0);
    const pinned::ForcesT<double> F0 = forcesAt(m, 0.0), Fs = forcesAt(m, s);
    // Each robot's lateral force changes by s (e(phi) = -+ n(beta_j)), its longitudinal ones do not.
    for (int j = 0; j < 2; ++j)
      worstLateral = std::max(worstLateral, std::abs(std::abs(Fs.Fy(j) - F0.Fy(j)) - s) / s);
    worstFx = std::max(worstFx, (Fs.Fx - F0.Fx).norm() / (s + F0.Fx.norm()));
    REQUIRE(rel(torquesFromForces(m, Fs), t0) < 1e-12);
  }
  INFO("|per_newton| / r " << worstPer << ", torques vs s " << worstTau << ", |dFy| - s " << worstLateral
                          << ", dFx " << worstFx);
  CHECK(worstPer < 1e-15);
  CHECK(worstTau < 1e-12);
  CHECK(worstLateral < 1e-12);
  CHECK(worstFx < 1e-13);
}

TEST_CASE("friction demand by hand: straight line at constant speed and at constant acceleration",
          "[pinned][forces][friction]") {
  Parameters p = Parameters::defaults();
  p.setStaticWheelLoads();
  Configuration q = Configuration::Zero();
  q(kXM) = 1.0;
  q(kPhi) = q(kBeta1) = q(kBeta2) = 0.3;  // tandem, straight
  const double v = 0.4;
  const WheelVector u = WheelVector::Constant(v / p.r);
  {
    // Constant speed: only rolling resistance, which the wheels' torques meet;
    // no ground force, no demand.
    const Motion m{p, q, u, WheelVector::Zero()};
    const pinned::ForcesT<double> F = forcesAt(m, 0.0);
    CHECK(F.F1.norm() < 1e-15);
    CHECK(F.F2.norm() < 1e-15);
    CHECK(F.Fx.norm() < 1e-15);
    CHECK(F.Fy.norm() < 1e-15);
    CHECK(F.mu.norm() < 1e-15);
    CHECK(rel(pinned::inverseDynamics(p, q, u, m.a), (p.N.cwiseProduct(p.f)).eval()) < 1e-15);
  }
  {
    // Constant acceleration a0: each robot pushes half the beam, F_j = m0 a0 e / 2,
    // each wheel carries half of (m1 + 2 m11 + m0 / 2) a0 along the heading.
    const double a0 = 0.7;
    const Motion m{p, q, u, WheelVector::Constant(a0 / p.r)};
    const pinned::ForcesT<double> F = forcesAt(m, 0.0);
    const Vec2 expectedF = p.m0 * a0 / 2 * e(0.3);
    CHECK(rel(F.F1, expectedF) < 1e-14);
    CHECK(rel(F.F2, expectedF) < 1e-14);
    const double Fx = (p.m1 + 2 * p.m11 + p.m0 / 2) * a0 / 2;
    CHECK(rel(F.Fx, WheelVector::Constant(Fx).eval()) < 1e-14);
    CHECK(F.Fy.norm() < 1e-13);
    for (int w = 0; w < 4; ++w) CHECK(F.mu(w) == Approx(Fx / p.N(w)).epsilon(1e-14));
    const WheelVector tau = WheelVector::Constant(p.Iz11 * a0 / p.r + p.r * Fx) + p.N.cwiseProduct(p.f);
    CHECK(rel(pinned::inverseDynamics(p, q, u, m.a), tau) < 1e-14);
  }
}

TEST_CASE("friction demand is |(Fx_ij, Fy_j N_ij / (N_1j + N_2j))| / N_ij, and the N = 0 cases",
          "[pinned][forces][friction]") {
  RandomModel rnd(924);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const pinned::ForcesT<double> F = forcesAt(m, rnd.uniform(-50.0, 50.0));
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        const int w = 2 * j + i;
        const double share = m.p.N(w) / (m.p.N(2 * j) + m.p.N(2 * j + 1));
        const double expected = std::hypot(F.Fx(w), share * F.Fy(j)) / m.p.N(w);
        worst = std::max(worst, std::abs(F.mu(w) - expected) / expected);
      }
    }
  }
  INFO("largest relative error " << worst);
  CHECK(worst < 1e-15);

  Parameters p = Parameters::defaults();
  p.N << 0.0, 40.0, 0.0, 0.0;
  const WheelVector Fx(3.0, 4.0, 0.0, 0.0);
  const Eigen::Vector2d Fy(10.0, 0.0);
  const WheelVector mu = pinned::frictionDemand(p, Fx, Fy);
  CHECK(std::isinf(mu(0)));  // no load, a force: it slips at any friction
  CHECK(mu(1) == Approx(std::hypot(4.0, 10.0) / 40.0));  // carries all of Fy_1
  CHECK(mu(2) == 0.0);  // no load, no force
  CHECK(mu(3) == 0.0);
  const WheelVector mu2 = pinned::frictionDemand(p, Fx, Eigen::Vector2d(0.0, 6.0));
  CHECK(std::isinf(mu2(2)));  // both unloaded: each takes half of Fy_2
  CHECK(std::isinf(mu2(3)));
}
