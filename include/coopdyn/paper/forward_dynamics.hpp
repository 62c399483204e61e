#pragma once
/// @file forward_dynamics.hpp
/// @brief Forward dynamics: wheel accelerations from torques (eq. 4.4).

#include <Eigen/Cholesky>
#include <cassert>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/paper/projected_dynamics.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

/// x (4) with K x = b for the robot-velocity inertia K of robotInertia()
/// (symmetric positive definite), by block elimination. In the blocks of
/// the two robots, K = [[A, B], [B^T, C]], A is diagonal: a robot's own
/// speed and yaw rate do not couple (K(0,1) = 0). So x_2 = S^-1 (b_2 -
/// B^T A^-1 b_1) with the Schur complement S = C - B^T A^-1 B (2x2, SPD),
/// solved by Cramer's rule, and x_1 = A^-1 (b_1 - B x_2): three divisions,
/// no square root. It agrees with a Cholesky solve (Eigen::LLT) to rounding
/// and costs a fraction of it: Eigen's LLT runs its generic loop even for a
/// fixed 4x4, and a Cholesky factorisation chains four square roots and
/// four divisions (bench/, "forward_dynamics").
template <typename Scalar>
WheelVectorT<Scalar> solveRobotInertia(const WheelMatrixT<Scalar>& K, const WheelVectorT<Scalar>& b) {
  assert(K(0, 1) == Scalar(0) && "solveRobotInertia: K(0,1) must be zero (robotInertia)");
  const Scalar ia0 = Scalar(1) / K(0, 0), ia1 = Scalar(1) / K(1, 1);  // A^-1
  const Scalar B00 = K(0, 2), B01 = K(0, 3), B10 = K(1, 2), B11 = K(1, 3);
  const Scalar S00 = K(2, 2) - (B00 * B00 * ia0 + B10 * B10 * ia1);
  const Scalar S01 = K(2, 3) - (B00 * B01 * ia0 + B10 * B11 * ia1);
  const Scalar S11 = K(3, 3) - (B01 * B01 * ia0 + B11 * B11 * ia1);
  const Scalar u0 = b(0) * ia0, u1 = b(1) * ia1;  // A^-1 b_1
  const Scalar h0 = b(2) - (B00 * u0 + B10 * u1), h1 = b(3) - (B01 * u0 + B11 * u1);
  const Scalar inverseDet = Scalar(1) / (S00 * S11 - S01 * S01);
  const Scalar y0 = (S11 * h0 - S01 * h1) * inverseDet, y1 = (S00 * h1 - S01 * h0) * inverseDet;
  WheelVectorT<Scalar> x;
  x << (b(0) - B00 * y0 - B01 * y1) * ia0, (b(1) - B10 * y0 - B11 * y1) * ia1, y0, y1;
  return x;
}

/// Wheel accelerations q_N_ddot (4, rad/s^2) under torques tau at
/// (q, q_N_dot): M_N q_N_ddot = Q_N - C_N q_N_dot, eq. 4.4.
///
/// Solved in robot velocities: K nu_dot = T^-T Q_N - C_nu nu for the 4x4 SPD
/// K (M_N = T^T K T) by block elimination (solveRobotInertia()), then
/// q_N_ddot = T^-1 nu_dot.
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
  const WheelVectorT<Scalar> nu_dot = solveRobotInertia(robotInertia(p, terms), rhs);
  return wheelSpeeds(p, nu_dot);
}

}  // namespace coopdyn
