// Compiled once (coopdyn_test_support) and linked into the tests that use
// it: the autodiff references cost more to compile than most tests.
#include "pinned/pinned_reference.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace coopdyn_pinned_test {

Eigen::Vector4d feasibilityRow(const Configuration& q) {
  using std::cos;
  return Eigen::Vector4d(cos(q(coopdyn::kBeta1) - q(coopdyn::kPhi)), 0.0,
                         -cos(q(coopdyn::kBeta2) - q(coopdyn::kPhi)), 0.0);
}

Mat94 pinnedVelocityMatrix(const Parameters& p, const Configuration& q) {
  Mat94 D;
  for (int k = 0; k < 4; ++k) D.col(k) = pinnedVelocity(p, q, WheelVector::Unit(k).eval());
  return D;
}

Configuration pinnedAcceleration(const Parameters& p, const Configuration& q, const WheelVector& u,
                                 const WheelVector& a) {
  const Configuration qd = pinnedVelocity(p, q, u);
  const ConfigurationT<TimeAD> qt =
      pinnedVelocity(p.cast<TimeAD>(), coopdyn_test::alongTime<9>(q, qd), coopdyn_test::alongTime<4>(u, a));
  return coopdyn_test::timeDerivative(qt);
}

Eigen::MatrixXd feasibleBasis(const Parameters& p, const Configuration& q, double zero) {
  const Eigen::Vector4d row = coopdyn::wheelForces(p, feasibilityRow(q));
  if (row.norm() <= zero) return Eigen::Matrix4d::Identity();
  Eigen::FullPivLU<Eigen::Matrix<double, 1, 4>> lu(row.transpose());
  Eigen::MatrixXd Z = lu.kernel();
  return Eigen::HouseholderQR<Eigen::MatrixXd>(Z).householderQ() * Eigen::MatrixXd::Identity(4, Z.cols());
}

double feasibilityBias(const Parameters& p, const Configuration& q, const WheelVector& u) {
  using std::sin;
  const Eigen::Vector4d nu = coopdyn::robotVelocities(p, u);
  const double phid = pinnedVelocity(p, q, u)(coopdyn::kPhi);
  const double g1 = q(coopdyn::kBeta1) - q(coopdyn::kPhi), g2 = q(coopdyn::kBeta2) - q(coopdyn::kPhi);
  // g_dot = (-sin gamma_1 gamma_1_dot, 0, sin gamma_2 gamma_2_dot, 0).
  const Eigen::Vector4d g_dot(-sin(g1) * (nu(1) - phid), 0.0, sin(g2) * (nu(3) - phid), 0.0);
  return -g_dot.dot(nu);
}

WheelVector feasibleAcceleration(const Parameters& p, const Configuration& q, const WheelVector& u,
                                 const WheelVector& raw) {
  const Eigen::Vector4d g = feasibilityRow(q);
  const Eigen::Vector4d w = coopdyn::wheelForces(p, g);  // g . T a = w . a
  if (w.norm() == 0.0) return raw;
  return raw + w * ((feasibilityBias(p, q, u) - w.dot(raw)) / w.squaredNorm());
}

Motion randomMotion(coopdyn_test::RandomModel& rnd) {
  Motion m;
  m.p = rnd.parameters();
  m.q = rnd.configuration();
  const Eigen::MatrixXd Z = feasibleBasis(m.p, m.q);
  m.u = Z * (Z.transpose() * rnd.wheelSpeeds());
  m.a = feasibleAcceleration(m.p, m.q, m.u, rnd.wheelAccelerations());
  return m;
}

Configuration nearPerpendicular(coopdyn_test::RandomModel& rnd, double offset1, double offset2) {
  Configuration q = rnd.configuration();
  const double sign1 = rnd.uniform(0, 1) < 0.5 ? 1.0 : -1.0, sign2 = rnd.uniform(0, 1) < 0.5 ? 1.0 : -1.0;
  q(coopdyn::kBeta1) = q(coopdyn::kPhi) + sign1 * M_PI / 2 + offset1;
  q(coopdyn::kBeta2) = q(coopdyn::kPhi) + sign2 * M_PI / 2 + offset2;
  return q;
}

Motion perpendicularMotion(coopdyn_test::RandomModel& rnd) {
  Motion m;
  m.p = rnd.parameters();
  m.q = nearPerpendicular(rnd, 0.0, 0.0);
  Eigen::Vector4d nu(rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2), 0.0);
  const double s1 = std::sin(m.q(coopdyn::kBeta1) - m.q(coopdyn::kPhi));
  const double s2 = std::sin(m.q(coopdyn::kBeta2) - m.q(coopdyn::kPhi));
  const double phid = (nu(0) * s1 - nu(2) * s2) / m.p.l;
  // v_1 s_1 (omega_1 - phi_dot) = v_2 s_2 (omega_2 - phi_dot).
  nu(3) = phid + nu(0) * s1 * (nu(1) - phid) / (nu(2) * s2);
  m.u = coopdyn::wheelSpeeds(m.p, nu);
  m.a = rnd.wheelAccelerations();
  return m;
}

ProjectedLagrange projectedLagrange(const Motion& m, double zero) {
  const Mat94 D = pinnedVelocityMatrix(m.p, m.q);
  const Eigen::MatrixXd Z = feasibleBasis(m.p, m.q, zero);
  const Configuration L =
      coopdyn_test::lagrangeEquations(m.p, m.q, D * m.u, pinnedAcceleration(m.p, m.q, m.u, m.a));
  const WheelVector R = coopdyn::rollingResistanceTorque(m.p, m.u);
  ProjectedLagrange out;
  out.A = Z.transpose();
  const Eigen::VectorXd NL = Z.transpose() * (D.transpose() * L);
  out.b = NL + Z.transpose() * R;
  out.scale = NL.norm() + (Z.transpose() * R).norm();
  return out;
}

NewtonEuler newtonEuler(const Motion& m, double s, bool direction) {
  const Parameters& p = m.p;
  const Configuration qd = pinnedVelocity(p, m.q, m.u);
  const Configuration qdd = pinnedAcceleration(p, m.q, m.u, m.a);
  ConfigurationT<Time2AD> q2;
  for (int i = 0; i < 9; ++i) {
    const TimeAD value(m.q(i), Eigen::Matrix<double, 1, 1>::Constant(qd(i)));
    const TimeAD rate(qd(i), Eigen::Matrix<double, 1, 1>::Constant(qdd(i)));
    q2(i) = Time2AD(value, Eigen::Matrix<TimeAD, 1, 1>::Constant(rate));
  }
  const Geometry<Time2AD> G2(p.cast<Time2AD>(), q2);
  const auto acc = [](const Eigen::Matrix<Time2AD, 2, 1>& r) {
    return Vec2(r(0).derivatives()(0).derivatives()(0), r(1).derivatives()(0).derivatives()(0));
  };
  const Geometry<double> G(p, m.q);
  const double phi = m.q(coopdyn::kPhi), beta[2] = {m.q(coopdyn::kBeta1), m.q(coopdyn::kBeta2)};
  const double beta_dd[2] = {qdd(coopdyn::kBeta1), qdd(coopdyn::kBeta2)};

  Eigen::Matrix<double, 10, 10> A = Eigen::Matrix<double, 10, 10>::Zero();
  Eigen::Matrix<double, 10, 1> rhs = Eigen::Matrix<double, 10, 1>::Zero();
  // Beam: m0 a_M = F1 + F2; I0z phi_ddot = (A1 - M) x F1 + (A2 - M) x F2.
  A.block<2, 2>(0, 0).setIdentity();
  A.block<2, 2>(0, 2).setIdentity();
  rhs.segment<2>(0) = p.m0 * acc(G2.M);
  const Vec2 r1 = G.A[0] - G.M, r2 = G.A[1] - G.M;
  A(2, 0) = -r1(1);
  A(2, 1) = r1(0);
  A(2, 2) = -r2(1);
  A(2, 3) = r2(0);
  rhs(2) = p.I0z * qdd(coopdyn::kPhi);
  // Robot j (frame + two wheels as planar bodies): -F_j at A_j, Fx_ij e(beta_j)
  // at wheel ij, Fy_j n(beta_j) through A_j; forces, and moments about the
  // world origin = d/dt of the angular momentum about it.
  for (int j = 0; j < 2; ++j) {
    const int row = 3 + 3 * j, F = 2 * j;
    const Vec2 ej = e(beta[j]), nj = n(beta[j]);
    Vec2 momentum_rate_force = p.m1 * acc(G2.C[j]);
    double momentum_rate_moment = cross(G.C[j], Vec2(p.m1 * acc(G2.C[j]))) + p.Iz1 * beta_dd[j];
    for (int i = 0; i < 2; ++i) {
      momentum_rate_force += p.m11 * acc(G2.W[j][i]);
      momentum_rate_moment += cross(G.W[j][i], Vec2(p.m11 * acc(G2.W[j][i]))) + p.Ix11 * beta_dd[j];
    }
    // Force rows.
    A.block<2, 2>(row, F) = -Eigen::Matrix2d::Identity();
    for (int i = 0; i < 2; ++i) A.block<2, 1>(row, 4 + 2 * j + i) = ej;
    A.block<2, 1>(row, 8 + j) = nj;
    rhs.segment<2>(row) = momentum_rate_force;
    // Moment row: A_j x (-F_j) + sum W_ij x (Fx_ij e_j) + A_j x (Fy_j n_j).
    A(row + 2, F) = G.A[j](1);
    A(row + 2, F + 1) = -G.A[j](0);
    for (int i = 0; i < 2; ++i) A(row + 2, 4 + 2 * j + i) = cross(G.W[j][i], ej);
    A(row + 2, 8 + j) = cross(G.A[j], nj);
    rhs(row + 2) = momentum_rate_moment;
  }
  // Internal force.
  const Vec2 ep = e(phi);
  A(9, 0) = ep(0) / 2;
  A(9, 1) = ep(1) / 2;
  A(9, 2) = -ep(0) / 2;
  A(9, 3) = -ep(1) / 2;
  rhs(9) = s;
  if (direction) rhs = Eigen::Matrix<double, 10, 1>::Unit(9);
  const Eigen::Matrix<double, 10, 1> x = A.fullPivLu().solve(rhs);
  NewtonEuler out;
  out.F1 = x.segment<2>(0);
  out.F2 = x.segment<2>(2);
  out.Fx = x.segment<4>(4);
  out.Fy = x.segment<2>(8);
  // Wheel spin: Iz11 alpha_ddot = tau - r Fx - N f sign(alpha_dot).
  out.tau = direction ? WheelVector(p.r * out.Fx)
                      : WheelVector(p.Iz11 * m.a + p.r * out.Fx + coopdyn::rollingResistanceTorque(p, m.u));
  return out;
}
}  // namespace coopdyn_pinned_test
