// Kinematics of the pinned beam against the rigid-body geometry: J_p q_dot = 0
// on feasible speeds, q_ddot = d/dt q_dot, the rank of J_p, and the wheel
// centres' velocities (rolling without slip) by autodiff of their positions.
#include <catch2/catch.hpp>

#include <Eigen/SVD>

#include "coopdyn/coopdyn.hpp"
#include "coopdyn/pinned.hpp"
#include "pinned/pinned_reference.hpp"
#include "support/random_model.hpp"
#include "support/tolerance.hpp"
#include "support/test_scalars.hpp"

using namespace coopdyn;
using namespace coopdyn_pinned_test;
using coopdyn_test::RandomModel;

TEMPLATE_TEST_CASE("J_p q_dot = 0 for feasible wheel speeds, and q_dot is the geometric one",
                   "[pinned][kinematics]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd(911);
  double worstResidual = 0.0, worstVelocity = 0.0, worstProjected = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const ParametersT<S> p = m.p.cast<S>();
    const ConfigurationT<S> q = m.q.cast<S>();
    const ConfigurationT<S> qd = pinned::generalizedVelocity(p, q, m.u.cast<S>().eval());
    const double scale = qd.template cast<double>().norm();
    worstResidual = std::max(worstResidual, double(pinned::constraintResidual(p, q, qd).norm()) / scale);
    worstVelocity = std::max(worstVelocity, rel(qd, pinnedVelocity(m.p, m.q, m.u)));
    // feasibleWheelSpeeds() of any draw is feasible, and leaves a feasible one alone.
    const WheelVectorT<S> raw = rnd.wheelSpeeds().cast<S>();
    const WheelVectorT<S> fe = pinned::feasibleWheelSpeeds(p, q, raw);
    const ConfigurationT<S> qdf = pinned::generalizedVelocity(p, q, fe);
    worstResidual = std::max(worstResidual, double(pinned::constraintResidual(p, q, qdf).norm() / qdf.norm()));
    worstProjected = std::max(worstProjected, rel(pinned::feasibleWheelSpeeds(p, q, m.u.cast<S>().eval()), m.u));
  }
  INFO("J_p q_dot " << worstResidual << ", q_dot " << worstVelocity << ", re-projection " << worstProjected);
  const double tol = std::is_same<S, double>::value ? 1e-14 : 1e-5;
  CHECK(worstResidual < tol);
  CHECK(worstVelocity < tol);
  CHECK(worstProjected < tol);
}

TEST_CASE("negative control: infeasible wheel speeds leave a residual of g . nu", "[pinned][kinematics]") {
  RandomModel rnd(912);
  for (int k = 0; k < 100; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const WheelVector u = rnd.wheelSpeeds();
    const double g = pinned::speedResidual(p, q, u);
    REQUIRE(g == Approx(feasibilityRow(q).dot(robotVelocities(p, u))).margin(1e-12));
    // The residual is shared between the ends along e(phi): |J_p q_dot| = |g| / sqrt(2).
    const Configuration qd = pinned::generalizedVelocity(p, q, u);
    REQUIRE(pinned::constraintResidual(p, q, qd).norm() == Approx(std::abs(g) / std::sqrt(2.0)).epsilon(1e-10));
  }
}

TEST_CASE("J_p annihilates the geometric null-space basis D_p Z", "[pinned][kinematics]") {
  RandomModel rnd(913);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const Eigen::MatrixXd N = pinnedVelocityMatrix(p, q) * feasibleBasis(p, q);
    worst = std::max(worst, (pinned::constraintJacobian(p, q) * N).norm() / N.norm());
  }
  INFO("largest ||J_p N|| / ||N|| " << worst);
  CHECK(worst < 1e-15);
}

TEST_CASE("q_ddot is the autodiff time derivative of q_dot, and the acceleration residual of the speed residual",
          "[pinned][kinematics][autodiff]") {
  RandomModel rnd(914);
  double worstAcc = 0.0, worstResidual = 0.0, worstBias = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    // Any wheel speeds and accelerations: q_ddot is d/dt q_dot along them.
    const WheelVector u = rnd.wheelSpeeds(), a = rnd.wheelAccelerations();
    const Configuration qd = pinned::generalizedVelocity(p, q, u);
    const ParametersT<TimeAD> pt = p.cast<TimeAD>();
    const ConfigurationT<TimeAD> q_t = coopdyn_test::alongTime<9>(q, qd);
    const WheelVectorT<TimeAD> u_t = coopdyn_test::alongTime<4>(u, a);
    const Configuration ad = coopdyn_test::timeDerivative(pinned::generalizedVelocity(pt, q_t, u_t));
    worstAcc = std::max(worstAcc, rel(pinned::generalizedAcceleration(p, q, u, a), ad));
    // d/dt (g . nu) = g . nu_dot - b along q_dot = generalizedVelocity (feasible or not).
    const double dg = pinned::speedResidual(pt, q_t, u_t).derivatives()(0);
    const double acc = pinned::accelerationResidual(p, q, u, a);
    worstResidual = std::max(worstResidual, std::abs(acc - dg) / (1.0 + std::abs(dg)));
    // b against the test's own g_dot . nu.
    const pinned::BeamFrameTermsT<double> t(q);
    const double b = pinned::feasibilityBias(p, t, robotVelocities(p, u));
    worstBias = std::max(worstBias, std::abs(b - feasibilityBias(p, q, u)) / (1.0 + std::abs(b)));
  }
  INFO("q_ddot " << worstAcc << ", acceleration residual " << worstResidual << ", b " << worstBias);
  CHECK(worstAcc < 1e-13);
  CHECK(worstResidual < 1e-12);
  CHECK(worstBias < 1e-12);
}

TEST_CASE("each wheel centre rolls without slip along a feasible motion (autodiff of the geometry)",
          "[pinned][kinematics][autodiff]") {
  RandomModel rnd(915);
  double worst = 0.0, worstLength = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const Configuration qd = pinned::generalizedVelocity(m.p, m.q, m.u);
    const Geometry<TimeAD> G(m.p.cast<TimeAD>(), coopdyn_test::alongTime<9>(m.q, qd));
    const double beta[2] = {m.q(kBeta1), m.q(kBeta2)};
    double scale = 0.0;
    Eigen::Matrix<double, 8, 1> err;
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        const Vec2 wd = coopdyn_test::timeDerivative(G.W[j][i]);
        // Wheel ij's centre moves at r alpha_ij_dot along e(beta_j), nothing sideways.
        const Vec2 rolling = m.p.r * m.u(2 * j + i) * e(beta[j]);
        err.segment<2>(4 * j + 2 * i) = wd - rolling;
        scale = std::max(scale, rolling.norm());
      }
    }
    worst = std::max(worst, err.norm() / std::max(scale, 1e-12));
    // |A_1 - A_2| = l is kept: d/dt |A_1 - A_2|^2 = 0.
    const Eigen::Matrix<TimeAD, 2, 1> d = G.A[0] - G.A[1];
    worstLength = std::max(worstLength, std::abs(d.squaredNorm().derivatives()(0)) / (m.p.l * qd.norm()));
  }
  INFO("wheel slip " << worst << ", d/dt |A1 - A2|^2 " << worstLength);
  CHECK(worst < 1e-13);
  CHECK(worstLength < 1e-14);
}

TEST_CASE("J_p has rank 6 off the perpendicular set and 5 on it", "[pinned][kinematics]") {
  RandomModel rnd(916);
  double smallestOff = 1.0, largestOn = 0.0, fifthOn = 1.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const Eigen::JacobiSVD<Eigen::MatrixXd> off(pinned::constraintJacobian(p, q));
    smallestOff = std::min(smallestOff, off.singularValues()(5) / off.singularValues()(0));
    const Configuration qp = nearPerpendicular(rnd, 0.0, 0.0);
    REQUIRE(pinned::BeamFrameTermsT<double>(qp).perpendicular());
    const Eigen::JacobiSVD<Eigen::MatrixXd> on(pinned::constraintJacobian(p, qp));
    largestOn = std::max(largestOn, on.singularValues()(5) / on.singularValues()(0));
    fifthOn = std::min(fifthOn, on.singularValues()(4) / on.singularValues()(0));
  }
  INFO("off the set: smallest sigma_6/sigma_1 " << smallestOff << "; on it: largest sigma_6/sigma_1 " << largestOn
                                                << ", smallest sigma_5/sigma_1 " << fifthOn);
  CHECK(smallestOff > 1e-8);
  CHECK(largestOn < 1e-14);
  CHECK(fifthOn > 1e-4);
}
