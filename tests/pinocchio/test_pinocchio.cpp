// coopdyn against an independent rigid-body implementation: the same seven
// bodies as a Pinocchio kinematic tree (bench/pinocchio/pinocchio_peer.cpp),
// M by CRBA, the bias by nonLinearEffects or RNEA, changed to the paper's
// coordinates and projected with D. Agreement to 1e-10 (relative) at random
// states and random parameters shows that eq. 3.8 is the energy of the bodies
// placed as in docs/model.md, that C is its Christoffel matrix, and that the
// closed forms of M_N, C_N q_N_dot, the inverse and the forward dynamics are
// those of that system.
#include <catch2/catch.hpp>

#include "coopdyn/paper/energy.hpp"
#include "coopdyn/paper/forward_dynamics.hpp"
#include "coopdyn/core/generalized_dynamics.hpp"
#include "coopdyn/paper/inverse_dynamics.hpp"
#include "coopdyn/paper/projected_dynamics.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "pinocchio_peer.hpp"
#include "support/random_model.hpp"
#include "support/tolerance.hpp"

using coopdyn::Configuration;
using coopdyn::GeneralizedMatrix;
using coopdyn::Parameters;
using coopdyn::WheelMatrix;
using coopdyn::WheelVector;
using coopdyn_test::relativeError;

namespace {

// Agreement between two independent implementations, summed over a dozen
// floating-point operations on each side: far above the rounding of either
// (~1e-15), far below any wrong term (a sign, a factor 2, a missing body).
constexpr double kTolerance = 1e-10;
constexpr int kParameterSets = 25;
constexpr int kStatesPerSet = 40;

coopdyn_pinocchio::BodyParameters bodies(const Parameters& p) {
  return {p.m0, p.m1, p.m11, p.I0z, p.Iz1, p.Iz11, p.Ix11, p.r, p.l, p.l1, p.l2};
}

GeneralizedMatrix mass(const coopdyn_pinocchio::Peer& peer, const Configuration& q) {
  GeneralizedMatrix M;
  peer.massMatrix(q.data(), M.data());
  return M;
}

// Runs check(p, peer, q, qN_dot, qN_ddot, tau) at random parameters and states,
// the documented defaults first.
template <typename Check>
void forRandomModels(Check check) {
  coopdyn_test::RandomModel random;
  for (int set = 0; set < kParameterSets; ++set) {
    const Parameters p = set == 0 ? Parameters::defaults() : random.parameters();
    p.validate();
    const coopdyn_pinocchio::Peer peer(bodies(p));
    for (int i = 0; i < kStatesPerSet; ++i) {
      check(p, peer, random.configuration(), random.wheelSpeeds(), random.wheelAccelerations(),
            random.torques());
    }
  }
}

}  // namespace

TEST_CASE("the tree's mass matrix in the paper's coordinates is eq. 3.8's M", "[pinocchio]") {
  double worst = 0;
  forRandomModels([&](const Parameters& p, const coopdyn_pinocchio::Peer& peer, const Configuration& q,
                      const WheelVector&, const WheelVector&, const WheelVector&) {
    const double e = relativeError(mass(peer, q), coopdyn::massMatrix(p, q));
    worst = std::max(worst, e);
    REQUIRE(e < kTolerance);
  });
  INFO("worst relative error " << worst);
  CHECK(worst < kTolerance);
}

TEST_CASE("the tree's bias in the paper's coordinates is C q_dot, off the constraints too", "[pinocchio]") {
  coopdyn_test::RandomModel velocities(7u);
  double worst = 0;
  forRandomModels([&](const Parameters& p, const coopdyn_pinocchio::Peer& peer, const Configuration& q,
                      const WheelVector&, const WheelVector&, const WheelVector&) {
    Configuration q_dot;
    for (int k = 0; k < coopdyn::kNumCoordinates; ++k) q_dot(k) = velocities.uniform(-3.0, 3.0);
    Configuration h;
    peer.bias(q.data(), q_dot.data(), h.data());
    const double e = relativeError(h, coopdyn::coriolisMatrix(p, q, q_dot) * q_dot);
    worst = std::max(worst, e);
    REQUIRE(e < kTolerance);
  });
  INFO("worst relative error " << worst);
  CHECK(worst < kTolerance);
}

TEST_CASE("the tree's energy along D q_N_dot is the projected kinetic energy", "[pinocchio]") {
  forRandomModels([](const Parameters& p, const coopdyn_pinocchio::Peer& peer, const Configuration& q,
                     const WheelVector& w, const WheelVector&, const WheelVector&) {
    const double E = coopdyn::projectedKineticEnergy(p, q, w);
    REQUIRE(std::abs(peer.kineticEnergy(q.data(), w.data()) - E) < kTolerance * E);
  });
}

TEST_CASE("M_N by CRBA projected with G D is the closed form", "[pinocchio]") {
  double worst = 0;
  forRandomModels([&](const Parameters& p, const coopdyn_pinocchio::Peer& peer, const Configuration& q,
                      const WheelVector&, const WheelVector&, const WheelVector&) {
    WheelMatrix MN;
    peer.projectedMassMatrix(q.data(), MN.data());
    const double e = relativeError(MN, coopdyn::projectedMassMatrix(p, q));
    worst = std::max(worst, e);
    REQUIRE(e < kTolerance);
  });
  INFO("worst relative error " << worst);
  CHECK(worst < kTolerance);
}

TEST_CASE("C_N q_N_dot by CRBA + nonLinearEffects and by RNEA is the closed form", "[pinocchio]") {
  double worst = 0;
  forRandomModels([&](const Parameters& p, const coopdyn_pinocchio::Peer& peer, const Configuration& q,
                      const WheelVector& w, const WheelVector&, const WheelVector&) {
    const WheelVector expected = coopdyn::projectedBias(p, q, w);
    WheelVector h, hRnea;
    peer.projectedBias(q.data(), w.data(), h.data());
    peer.projectedBiasRnea(q.data(), w.data(), hRnea.data());
    const double e = std::max(relativeError(h, expected), relativeError(hRnea, expected));
    worst = std::max(worst, e);
    REQUIRE(e < kTolerance);
  });
  INFO("worst relative error " << worst);
  CHECK(worst < kTolerance);
}

TEST_CASE("inverse dynamics by the tree is coopdyn's inverse dynamics", "[pinocchio]") {
  double worst = 0;
  forRandomModels([&](const Parameters& p, const coopdyn_pinocchio::Peer& peer, const Configuration& q,
                      const WheelVector& w, const WheelVector& a, const WheelVector&) {
    const WheelVector expected = coopdyn::inverseDynamics(p, q, w, a);
    const WheelVector resistance = coopdyn::rollingResistanceTorque(p, w);
    WheelVector QN, QNRnea;
    peer.projectedForces(q.data(), w.data(), a.data(), QN.data());
    peer.projectedForcesRnea(q.data(), w.data(), a.data(), QNRnea.data());
    const double e = std::max(relativeError(WheelVector(QN + resistance), expected),
                              relativeError(WheelVector(QNRnea + resistance), expected));
    worst = std::max(worst, e);
    REQUIRE(e < kTolerance);
  });
  INFO("worst relative error " << worst);
  CHECK(worst < kTolerance);
}

TEST_CASE("forward dynamics by the tree is coopdyn's forward dynamics", "[pinocchio]") {
  forRandomModels([](const Parameters& p, const coopdyn_pinocchio::Peer& peer, const Configuration& q,
                     const WheelVector& w, const WheelVector&, const WheelVector& tau) {
    const WheelVector QN = coopdyn::projectedGeneralizedForces(p, w, tau);
    WheelVector a;
    peer.projectedAccelerations(q.data(), w.data(), QN.data(), a.data());
    // M_N's condition number (up to ~1e4 for the random parameters) enters
    // a solve; the tolerance stays relative to the result.
    REQUIRE(relativeError(a, coopdyn::forwardDynamics(p, q, w, tau)) < kTolerance);
  });
}

TEST_CASE("the comparison detects a wrong tree", "[pinocchio]") {
  // The same checks fail for a tree with the frame's mass centre on the
  // wrong side of the axle (l2 -> -l2) or without the wheels' vertical
  // inertia: the agreement above is not a tautology.
  const Parameters p = Parameters::defaults();
  coopdyn_test::RandomModel random;
  const Configuration q = random.configuration();
  const WheelVector w = random.wheelSpeeds();
  coopdyn_pinocchio::BodyParameters flipped = bodies(p);
  flipped.l2 = -p.l2;
  coopdyn_pinocchio::BodyParameters noIx = bodies(p);
  noIx.Ix11 = 0.0;
  for (const auto& wrong : {flipped, noIx}) {
    const coopdyn_pinocchio::Peer peer(wrong);
    WheelMatrix MN;
    peer.projectedMassMatrix(q.data(), MN.data());
    CHECK(relativeError(MN, coopdyn::projectedMassMatrix(p, q)) > 1e-6);
  }
  const coopdyn_pinocchio::Peer peer(flipped);
  WheelVector h;
  peer.projectedBias(q.data(), w.data(), h.data());
  CHECK(relativeError(h, coopdyn::projectedBias(p, q, w)) > 1e-3);
}
