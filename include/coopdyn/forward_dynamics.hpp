#pragma once
/// @file forward_dynamics.hpp
/// @brief Forward dynamics: wheel accelerations from torques (eq. 4.4).

#include <Eigen/Cholesky>

#include "coopdyn/parameters.hpp"
#include "coopdyn/projected_dynamics.hpp"
#include "coopdyn/robot_velocities.hpp"
#include "coopdyn/rolling_resistance.hpp"
#include "coopdyn/types.hpp"

namespace coopdyn {

/// Wheel accelerations q_N_ddot (4, rad/s^2) under torques tau at
/// (q, q_N_dot): M_N q_N_ddot = Q_N - C_N q_N_dot, eq. 4.4.
///
/// Solved in robot velocities: K nu_dot = T^-T Q_N - C_nu nu with a Cholesky
/// factorisation of the 4x4 SPD K (M_N = T^T K T), then q_N_ddot = T^-1 nu_dot.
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
  const Eigen::LLT<WheelMatrixT<Scalar>> llt(robotInertia(p, terms));
  return wheelSpeeds(p, llt.solve(rhs));
}

}  // namespace coopdyn
