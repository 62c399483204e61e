#pragma once
// The generic formulation a user would write from the paper with
// dynamic-size Eigen matrices (Eigen::MatrixXd): D (eq. 2.4), M and C of
// eq. 3.8 / 3.13 written entry by entry, then the products of eq. 4.3,
// M_N = D^T M D and C_N = D^T (M D_dot + C D). It is the baseline of the
// benchmarks' "generic dynamic" column; bench_main.cpp checks at start-up
// that it agrees with coopdyn before anything is timed.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn_bench {
namespace dynamic {

using coopdyn::Parameters;
using Eigen::MatrixXd;
using Eigen::VectorXd;

inline MatrixXd kinematicMatrix(const Parameters& p, const VectorXd& q) {
  const double c1 = std::cos(q(3)), s1 = std::sin(q(3));
  const double c2 = std::cos(q(6)), s2 = std::sin(q(6));
  const double rq = p.r / 4, k = p.r / (4 * p.l1);
  MatrixXd D = MatrixXd::Zero(9, 4);
  D.row(0) << rq * c1, rq * c1, rq * c2, rq * c2;
  D.row(1) << rq * s1, rq * s1, rq * s2, rq * s2;
  D.row(2) << k, -k, k, -k;
  D(3, 0) = 2 * k;
  D(3, 1) = -2 * k;
  D(6, 2) = 2 * k;
  D(6, 3) = -2 * k;
  D(4, 0) = D(5, 1) = D(7, 2) = D(8, 3) = 1;
  return D;
}

inline MatrixXd kinematicMatrixDerivative(const Parameters& p, const VectorXd& q, const VectorXd& qN_dot) {
  const double rq = p.r / 4;
  const double w1 = p.r / (2 * p.l1) * (qN_dot(0) - qN_dot(1));
  const double w2 = p.r / (2 * p.l1) * (qN_dot(2) - qN_dot(3));
  MatrixXd Dd = MatrixXd::Zero(9, 4);
  Dd(0, 0) = Dd(0, 1) = -rq * std::sin(q(3)) * w1;
  Dd(0, 2) = Dd(0, 3) = -rq * std::sin(q(6)) * w2;
  Dd(1, 0) = Dd(1, 1) = rq * std::cos(q(3)) * w1;
  Dd(1, 2) = Dd(1, 3) = rq * std::cos(q(6)) * w2;
  return Dd;
}

inline MatrixXd constraintJacobian(const Parameters& p, const VectorXd& q) {
  const double c1 = std::cos(q(3)), s1 = std::sin(q(3));
  const double c2 = std::cos(q(6)), s2 = std::sin(q(6));
  const double k = p.r / (2 * p.l1);
  MatrixXd J = MatrixXd::Zero(5, 9);
  J.row(0) << 1, 0, 0, p.l1 / 2 * c1, -p.r / 2 * c1, 0, p.l1 / 2 * c2, -p.r / 2 * c2, 0;
  J.row(1) << 0, 1, 0, p.l1 / 2 * s1, -p.r / 2 * s1, 0, p.l1 / 2 * s2, -p.r / 2 * s2, 0;
  J.row(2) << 0, 0, 1, -0.5, 0, 0, -0.5, 0, 0;
  J.row(3) << 0, 0, 0, 1, -k, k, 0, 0, 0;
  J.row(4) << 0, 0, 0, 0, 0, 0, 1, -k, k;
  return J;
}

inline MatrixXd massMatrix(const Parameters& p, const VectorXd& q) {
  const double mu = p.m1 * p.l2;
  MatrixXd M = MatrixXd::Zero(9, 9);
  M(0, 0) = M(1, 1) = p.m0 + 2 * p.m1 + 4 * p.m11;
  M(2, 2) = p.I0z + p.l * p.l * (p.m1 / 2 + p.m11);
  M(3, 3) = M(6, 6) = mu * p.l2 + 2 * p.m11 * p.l1 * p.l1 + p.Iz1 + 2 * p.Ix11;
  M(4, 4) = M(5, 5) = M(7, 7) = M(8, 8) = p.Iz11;
  M(0, 3) = M(3, 0) = mu * std::sin(q(3));
  M(0, 6) = M(6, 0) = mu * std::sin(q(6));
  M(1, 3) = M(3, 1) = -mu * std::cos(q(3));
  M(1, 6) = M(6, 1) = -mu * std::cos(q(6));
  M(2, 3) = M(3, 2) = -mu * p.l / 2 * std::cos(q(2) - q(3));
  M(2, 6) = M(6, 2) = mu * p.l / 2 * std::cos(q(2) - q(6));
  return M;
}

inline MatrixXd coriolisMatrix(const Parameters& p, const VectorXd& q, const VectorXd& q_dot) {
  const double mu = p.m1 * p.l2;
  const double a = mu * p.l * std::sin(q(2) - q(3)) / 2;
  const double b = mu * p.l * std::sin(q(2) - q(6)) / 2;
  MatrixXd C = MatrixXd::Zero(9, 9);
  C(0, 3) = mu * std::cos(q(3)) * q_dot(3);
  C(0, 6) = mu * std::cos(q(6)) * q_dot(6);
  C(1, 3) = mu * std::sin(q(3)) * q_dot(3);
  C(1, 6) = mu * std::sin(q(6)) * q_dot(6);
  C(2, 3) = -a * q_dot(3);
  C(2, 6) = b * q_dot(6);
  C(3, 2) = a * q_dot(2);
  C(6, 2) = -b * q_dot(2);
  return C;
}

inline VectorXd resistance(const Parameters& p, const VectorXd& qN_dot) {
  VectorXd R(4);
  for (int i = 0; i < 4; ++i) R(i) = p.N(i) * p.f(i) * (qN_dot(i) > 0 ? 1.0 : qN_dot(i) < 0 ? -1.0 : 0.0);
  return R;
}

inline VectorXd generalizedForces(const Parameters& p, const VectorXd& qN_dot, const VectorXd& tau) {
  const VectorXd QN = tau - resistance(p, qN_dot);
  VectorXd Q = VectorXd::Zero(9);
  Q(4) = QN(0);
  Q(5) = QN(1);
  Q(7) = QN(2);
  Q(8) = QN(3);
  return Q;
}

inline MatrixXd projectedMassMatrix(const Parameters& p, const VectorXd& q) {
  const MatrixXd D = kinematicMatrix(p, q);
  return D.transpose() * massMatrix(p, q) * D;
}

inline MatrixXd projectedCoriolisMatrix(const Parameters& p, const VectorXd& q, const VectorXd& qN_dot) {
  const MatrixXd D = kinematicMatrix(p, q);
  const VectorXd q_dot = D * qN_dot;
  return D.transpose() *
         (massMatrix(p, q) * kinematicMatrixDerivative(p, q, qN_dot) + coriolisMatrix(p, q, q_dot) * D);
}

inline VectorXd projectedBias(const Parameters& p, const VectorXd& q, const VectorXd& qN_dot) {
  return projectedCoriolisMatrix(p, q, qN_dot) * qN_dot;
}

inline VectorXd projectedGeneralizedForces(const Parameters& p, const VectorXd& q, const VectorXd& qN_dot,
                                           const VectorXd& tau) {
  return kinematicMatrix(p, q).transpose() * generalizedForces(p, qN_dot, tau);
}

inline VectorXd inverseDynamics(const Parameters& p, const VectorXd& q, const VectorXd& qN_dot,
                                const VectorXd& qN_ddot) {
  return projectedMassMatrix(p, q) * qN_ddot + projectedCoriolisMatrix(p, q, qN_dot) * qN_dot +
         resistance(p, qN_dot);
}

inline VectorXd forwardDynamics(const Parameters& p, const VectorXd& q, const VectorXd& qN_dot,
                                const VectorXd& tau) {
  const VectorXd rhs =
      projectedGeneralizedForces(p, q, qN_dot, tau) - projectedCoriolisMatrix(p, q, qN_dot) * qN_dot;
  return projectedMassMatrix(p, q).llt().solve(rhs);
}

/// lambda from eq. 3.13 by least squares: J^T lambda = M q_ddot + C q_dot - Q,
/// (J J^T) lambda = J (M q_ddot + C q_dot - Q).
inline VectorXd constraintForces(const Parameters& p, const VectorXd& q, const VectorXd& qN_dot,
                                 const VectorXd& qN_ddot, const VectorXd& tau) {
  const MatrixXd D = kinematicMatrix(p, q);
  const VectorXd q_dot = D * qN_dot;
  const VectorXd q_ddot = D * qN_ddot + kinematicMatrixDerivative(p, q, qN_dot) * qN_dot;
  const VectorXd residual =
      massMatrix(p, q) * q_ddot + coriolisMatrix(p, q, q_dot) * q_dot - generalizedForces(p, qN_dot, tau);
  const MatrixXd J = constraintJacobian(p, q);
  return (J * J.transpose()).llt().solve(J * residual);
}

inline double kineticEnergy(const Parameters& p, const VectorXd& q, const VectorXd& qN_dot) {
  const VectorXd q_dot = kinematicMatrix(p, q) * qN_dot;
  return 0.5 * q_dot.dot(massMatrix(p, q) * q_dot);
}

}  // namespace dynamic
}  // namespace coopdyn_bench
