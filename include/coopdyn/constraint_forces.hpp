#pragma once
/// @file constraint_forces.hpp
/// @brief The Lagrange multipliers lambda of eq. 3.13: the constraint forces
/// the projection of Section 4 removes, recovered for a given motion.

#include <cmath>

#include "coopdyn/generalized_dynamics.hpp"
#include "coopdyn/kinematics.hpp"
#include "coopdyn/parameters.hpp"
#include "coopdyn/rolling_resistance.hpp"
#include "coopdyn/types.hpp"

namespace coopdyn {

/// lambda (5) with M q_ddot + C q_dot = Q + J^T lambda (eq. 3.13), where
/// q_dot = D q_N_dot and q_ddot = D q_N_ddot + D_dot q_N_dot (eq. 4.1).
///
/// Each lambda_k is the multiplier of row k of J (docs/model.md); J^T lambda
/// is the generalised constraint force:
/// - lambda_1, lambda_2 (N): the x and y components of the contact force that
///   keeps M moving with the robots' mean velocity; they act on x_M, y_M and,
///   through the lever arm r/2, on the wheels alpha_11, alpha_12 and, through
///   l1/2, on the headings.
/// - lambda_3 (N m): the moment that ties the beam's angle phi to the mean
///   heading (beta_1 + beta_2)/2; a pin joint could not transmit it.
/// - lambda_4, lambda_5 (N m): the yaw moments on robot 1 and 2 that tie the
///   heading beta_j to the difference of its wheel angles (the longitudinal
///   friction difference of its wheels times l1).
/// All nine equations hold when the motion obeys eq. 4.4 with these torques;
/// lambda is read from the rows x_M, y_M, phi, beta_1, beta_2, where J^T is
/// unit triangular.
/// @param tau wheel driving torques (4, N m)
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedA, typename DerivedT>
ConstraintVectorT<Scalar> constraintForces(const ParametersT<Scalar>& p,
                                           const Eigen::MatrixBase<DerivedQ>& q,
                                           const Eigen::MatrixBase<DerivedV>& qN_dot,
                                           const Eigen::MatrixBase<DerivedA>& qN_ddot,
                                           const Eigen::MatrixBase<DerivedT>& tau,
                                           const Scalar& width = Scalar(0)) {
  using std::cos;
  using std::sin;
  const ConfigurationT<Scalar> q_dot = generalizedVelocity(p, q, qN_dot);
  const ConfigurationT<Scalar> q_ddot =
      kinematicMatrix(p, q) * qN_ddot + kinematicMatrixDerivative(p, q, qN_dot) * qN_dot;
  const ConfigurationT<Scalar> residual = massMatrix(p, q) * q_ddot +
                                          coriolisMatrix(p, q, q_dot) * q_dot -
                                          generalizedForces(p, qN_dot, tau, width);
  const Scalar hl1 = p.l1 / Scalar(2);
  ConstraintVectorT<Scalar> lambda;
  lambda(0) = residual(kXM);
  lambda(1) = residual(kYM);
  lambda(2) = residual(kPhi);
  lambda(3) = residual(kBeta1) -
              hl1 * (cos(q(kBeta1)) * lambda(0) + sin(q(kBeta1)) * lambda(1)) + lambda(2) / Scalar(2);
  lambda(4) = residual(kBeta2) -
              hl1 * (cos(q(kBeta2)) * lambda(0) + sin(q(kBeta2)) * lambda(1)) + lambda(2) / Scalar(2);
  return lambda;
}

}  // namespace coopdyn
