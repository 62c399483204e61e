#pragma once
/// @file forward_dynamics.hpp
/// @brief Forward dynamics: wheel accelerations from torques (eq. 4.4).

#include <Eigen/Cholesky>
#include <cmath>

#include "coopdyn/parameters.hpp"
#include "coopdyn/projected_dynamics.hpp"
#include "coopdyn/robot_velocities.hpp"
#include "coopdyn/rolling_resistance.hpp"
#include "coopdyn/types.hpp"

namespace coopdyn {

/// x (4) with K x = b for a symmetric positive definite 4x4 K, by the
/// Cholesky factorisation K = L L^T written out: the algorithm of
/// Eigen::LLT (which reads the lower triangle too), agreeing with it to
/// rounding, at about a quarter of its cost, since Eigen runs its generic
/// loop even for a fixed 4x4 (bench/, "forward_dynamics"). No check: K must be positive
/// definite, which valid parameters guarantee for robotInertia().
template <typename Scalar>
WheelVectorT<Scalar> solvePositiveDefinite(const WheelMatrixT<Scalar>& K, const WheelVectorT<Scalar>& b) {
  using std::sqrt;
  Scalar L[4][4];     // lower triangle of L
  Scalar inverse[4];  // 1 / L(j, j)
  for (int j = 0; j < 4; ++j) {
    Scalar d = K(j, j);
    for (int k = 0; k < j; ++k) d -= L[j][k] * L[j][k];
    L[j][j] = sqrt(d);
    inverse[j] = Scalar(1) / L[j][j];
    for (int i = j + 1; i < 4; ++i) {
      Scalar s = K(i, j);
      for (int k = 0; k < j; ++k) s -= L[i][k] * L[j][k];
      L[i][j] = s * inverse[j];
    }
  }
  Scalar y[4];  // L y = b
  for (int i = 0; i < 4; ++i) {
    Scalar s = b(i);
    for (int k = 0; k < i; ++k) s -= L[i][k] * y[k];
    y[i] = s * inverse[i];
  }
  WheelVectorT<Scalar> x;  // L^T x = y
  for (int i = 3; i >= 0; --i) {
    Scalar s = y[i];
    for (int k = i + 1; k < 4; ++k) s -= L[k][i] * x(k);
    x(i) = s * inverse[i];
  }
  return x;
}

/// Wheel accelerations q_N_ddot (4, rad/s^2) under torques tau at
/// (q, q_N_dot): M_N q_N_ddot = Q_N - C_N q_N_dot, eq. 4.4.
///
/// Solved in robot velocities: K nu_dot = T^-T Q_N - C_nu nu with a Cholesky
/// factorisation of the 4x4 SPD K (M_N = T^T K T, solvePositiveDefinite()),
/// then q_N_ddot = T^-1 nu_dot.
/// Allocation-free. Parameters must be valid (ParametersT::validate()), which
/// makes K positive definite.
/// @param tau wheel driving torques M_ij (4, N m)
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedT>
WheelVectorT<Scalar> forwardDynamics(const ParametersT<Scalar>& p,
                                     const Eigen::MatrixBase<DerivedQ>& q,
                                     const Eigen::MatrixBase<DerivedV>& qN_dot,
                                     const Eigen::MatrixBase<DerivedT>& tau,
                                     const Scalar& width = Scalar(0)) {
  const FormationTerms<Scalar> terms(p, q);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelVectorT<Scalar> rhs =
      robotForces(p, projectedGeneralizedForces(p, qN_dot, tau, width)) - robotBias(terms, nu);
  // nu_dot is evaluated once: handing wheelSpeeds() a solve expression
  // would redo the solve for each coefficient it reads.
  const WheelVectorT<Scalar> nu_dot = solvePositiveDefinite(robotInertia(p, terms), rhs);
  return wheelSpeeds(p, nu_dot);
}

}  // namespace coopdyn
