// Two independent derivations of the pinned beam agree with the library's
// closed forms: Lagrange (eq. 3.8 by nested autodiff, projected on the
// feasible velocities) and Newton-Euler of the bodies in world coordinates
// (pinned_reference.hpp); and K, h are the Lagrangian ones of E.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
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

namespace {

template <typename S>
pinned::TorqueFamilyT<S> familyIn(const Motion& m) {
  return pinned::torqueFamily(m.p.cast<S>(), m.q.cast<S>().eval(), m.u.cast<S>().eval(), m.a.cast<S>().eval());
}

// Float inputs are the double ones rounded, so a float result is compared
// with the double reference to float's own accuracy.
template <typename S>
double familyTolerance() {
  return std::is_same<S, double>::value ? 1e-12 : 1e-4;
}

}  // namespace

TEMPLATE_TEST_CASE("the torque family satisfies the Lagrange equations of eq. 3.8 projected on null(J_p)",
                   "[pinned][lagrange]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd(901);
  double worst = 0.0, worstDirection = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const ProjectedLagrange L = projectedLagrange(m);
    REQUIRE(L.A.rows() == 3);
    const pinned::TorqueFamilyT<S> f = familyIn<S>(m);
    for (const double s : {0.0, -37.0, 250.0, 1e3}) {
      const Eigen::Vector4d tau = f.torques(S(s)).template cast<double>();
      const double scale = L.scale + (L.A * tau).norm();
      worst = std::max(worst, (L.A * tau - L.b).norm() / scale);
    }
    // The Lagrange solution set {tau : A tau = b} is one line whose direction
    // is per_newton: A has a one-dimensional kernel, parallel to it.
    Eigen::FullPivLU<Eigen::MatrixXd> lu(L.A);
    REQUIRE(lu.rank() == 3);
    const Eigen::Vector4d kernel = lu.kernel().col(0).normalized();
    const Eigen::Vector4d w = f.per_newton.template cast<double>().normalized();
    worstDirection = std::max(worstDirection, (w - w.dot(kernel) * kernel).norm());
  }
  INFO("largest relative residual " << worst << ", largest sine of the angle to the kernel " << worstDirection);
  CHECK(worst < familyTolerance<S>());
  CHECK(worstDirection < familyTolerance<S>());
}

TEST_CASE("negative control: the paper model's torques violate the pinned Lagrange equations",
          "[pinned][lagrange]") {
  RandomModel rnd(902);
  int violated = 0;
  for (int k = 0; k < 100; ++k) {
    const Motion m = randomMotion(rnd);
    const ProjectedLagrange L = projectedLagrange(m);
    const WheelVector paper = coopdyn::inverseDynamics(m.p, m.q, m.u, m.a);
    if ((L.A * paper - L.b).norm() / (L.scale + (L.A * paper).norm()) > 1e-3) ++violated;
  }
  CHECK(violated > 90);
}

TEST_CASE("on the perpendicular set the Lagrange torques are unique and equal the library's", "[pinned][lagrange]") {
  RandomModel rnd(903);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples / 10; ++k) {
    const Motion m = perpendicularMotion(rnd);
    const ProjectedLagrange L = projectedLagrange(m, 1e-12);
    REQUIRE(L.A.rows() == 4);  // four feasible directions: tau is determined
    const Eigen::Vector4d tauL = L.A.fullPivLu().solve(L.b);
    const pinned::TorqueFamilyT<double> f = familyIn<double>(m);
    REQUIRE(f.perpendicular);
    worst = std::max(worst, rel(f.zero_internal, tauL));
  }
  INFO("largest relative error " << worst);
  CHECK(worst < 1e-12);
}

TEMPLATE_TEST_CASE("Newton-Euler of the bodies in world coordinates gives the library's forces and torques",
                   "[pinned][newton_euler]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd(904);
  double worstTau = 0.0, worstPer = 0.0, worstForces = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const double s = rnd.uniform(-100.0, 100.0);
    const NewtonEuler ne = newtonEuler(m, s), ne0 = newtonEuler(m, 0.0);
    const pinned::TorqueFamilyT<S> f = familyIn<S>(m);
    worstTau = std::max(worstTau, rel(f.torques(S(s)), ne.tau));
    worstTau = std::max(worstTau, rel(f.zero_internal, ne0.tau));
    worstPer = std::max(worstPer, rel(f.per_newton, newtonEuler(m, 0.0, true).tau));
    const pinned::ForcesT<S> F =
        pinned::forces(m.p.cast<S>(), m.q.cast<S>().eval(), m.u.cast<S>().eval(), m.a.cast<S>().eval(), S(s));
    Eigen::Matrix<double, 10, 1> lib, ref;
    lib << F.F1.template cast<double>(), F.F2.template cast<double>(), F.Fx.template cast<double>(),
        F.Fy.template cast<double>();
    ref << ne.F1, ne.F2, ne.Fx, ne.Fy;
    worstForces = std::max(worstForces, rel(lib, ref));
  }
  INFO("torques " << worstTau << ", per_newton " << worstPer << ", forces " << worstForces);
  CHECK(worstTau < familyTolerance<S>());
  CHECK(worstPer < familyTolerance<S>());
  CHECK(worstForces < familyTolerance<S>());
}

TEMPLATE_TEST_CASE("K is SPD and its projection on the feasible speeds is the Hessian of eq. 3.8",
                   "[pinned][inertia]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  using Grad4AD = Eigen::AutoDiffScalar<Eigen::Vector4d>;
  RandomModel rnd(905);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Parameters p = rnd.parameters();
    const Configuration q = rnd.configuration();
    const WheelMatrixT<S> K =
        pinned::robotInertia(pinned::RobotInertiasT<S>(p.cast<S>()), pinned::BeamFrameTermsT<S>(q.cast<S>()));
    REQUIRE((K - K.transpose()).norm() == S(0));
    REQUIRE(Eigen::LLT<WheelMatrixT<S>>(K).info() == Eigen::Success);
    // H = d^2/dnu^2 E(q, D_p T^-1 nu): E is quadratic, its gradient at nu = e_j is column j.
    Eigen::Matrix4d H;
    const ParametersT<Grad4AD> pa = p.cast<Grad4AD>();
    ConfigurationT<Grad4AD> qa;
    for (int i = 0; i < 9; ++i) qa(i) = Grad4AD(q(i), Eigen::Vector4d::Zero());
    for (int j = 0; j < 4; ++j) {
      WheelVectorT<Grad4AD> nu;
      for (int i = 0; i < 4; ++i) nu(i) = Grad4AD(i == j ? 1.0 : 0.0, 4, i);
      const ConfigurationT<Grad4AD> qd = pinnedVelocity(pa, qa, coopdyn::wheelSpeeds(pa, nu));
      H.col(j) = coopdyn::kineticEnergy(pa, qa, qd).derivatives();
    }
    // Z: the feasible robot velocities, g . nu = 0.
    Eigen::FullPivLU<Eigen::Matrix<double, 1, 4>> lu(feasibilityRow(q).transpose());
    const Eigen::MatrixXd Z = lu.kernel();
    const Eigen::MatrixXd KZ = Z.transpose() * K.template cast<double>() * Z, HZ = Z.transpose() * H * Z;
    worst = std::max(worst, (KZ - HZ).norm() / HZ.norm());
  }
  INFO("largest relative error " << worst);
  CHECK(worst < coopdyn_test::Tolerance<S>::relative);
}

TEMPLATE_TEST_CASE("h satisfies nu . h = nu^T K_dot nu / 2 (K_dot by autodiff along the pinned motion)",
                   "[pinned][inertia]", COOPDYN_TEST_FLOATS) {
  using S = TestType;
  RandomModel rnd(906);
  double worst = 0.0;
  for (int k = 0; k < coopdyn_test::kSamples; ++k) {
    const Motion m = randomMotion(rnd);
    const Configuration qd = pinnedVelocity(m.p, m.q, m.u);
    const ConfigurationT<TimeAD> qt = coopdyn_test::alongTime<9>(m.q, qd);
    const WheelMatrixT<TimeAD> Kt = pinned::robotInertia(pinned::RobotInertiasT<TimeAD>(m.p.cast<TimeAD>()),
                                                         pinned::BeamFrameTermsT<TimeAD>(qt));
    const Eigen::Matrix4d K_dot = coopdyn_test::timeDerivative(Kt);
    const Eigen::Vector4d nu = coopdyn::robotVelocities(m.p, m.u);
    const ParametersT<S> ps = m.p.cast<S>();
    const WheelVectorT<S> h = pinned::robotBias(ps, pinned::RobotInertiasT<S>(ps),
                                                pinned::BeamFrameTermsT<S>(m.q.cast<S>()), nu.cast<S>());
    const double lhs = nu.dot(h.template cast<double>()), rhs = nu.dot(K_dot * nu) / 2;
    const double scale = nu.norm() * h.template cast<double>().norm() + std::abs(rhs);
    worst = std::max(worst, std::abs(lhs - rhs) / scale);
  }
  INFO("largest relative error " << worst);
  CHECK(worst < (std::is_same<S, double>::value ? 1e-13 : 1e-5));
}
