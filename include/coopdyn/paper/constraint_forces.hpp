#pragma once
/// @file constraint_forces.hpp
/// @brief The Lagrange multipliers lambda of eq. 3.13: the constraint forces
/// the projection of Section 4 removes, recovered for a given motion.

#include <cmath>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/paper/projected_dynamics.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

/// lambda (5) of eq. 3.13, M q_ddot + C q_dot = Q + J^T lambda, along the
/// motion q_dot = D q_N_dot, q_ddot = D q_N_ddot + D_dot q_N_dot (eq. 4.1).
///
/// J^T is unit triangular in the rows x_M, y_M, phi, beta_1, beta_2, and Q
/// is zero there (eq. 3.5), so lambda follows from those five rows of
/// M q_ddot + C q_dot alone, written out here in closed form: the motion fixes
/// the constraint forces, the torques do not enter. The four wheel rows then
/// hold exactly when the torques are the motion's inverse dynamics
/// (inverseDynamics()); for other torques no lambda satisfies all nine.
///
/// Each lambda_k is the multiplier of row k of J (docs/model.md):
/// - lambda_1, lambda_2 (N): the x and y components of the force that keeps
///   M moving with the robots' mean velocity; through J they also act on the
///   headings (lever l1/2) and on the wheels alpha_11, alpha_12 (lever r/2).
/// - lambda_3 (N m): the moment that ties the beam's angle phi to the mean
///   heading (beta_1 + beta_2)/2; a pin joint could not transmit it.
/// - lambda_4, lambda_5 (N m): the yaw moments on robot 1 and 2 that tie its
///   heading to the difference of its wheel angles.
/// The split into five numbers follows the choice of J's rows; J^T lambda,
/// the generalised constraint force, does not depend on it.
/// @param q generalised coordinates (9)
/// @param qN_dot wheel speeds (4, rad/s)
/// @param qN_ddot wheel accelerations (4, rad/s^2)
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedA>
ConstraintVectorT<Scalar> constraintForces(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                                           const Eigen::MatrixBase<DerivedV>& qN_dot,
                                           const Eigen::MatrixBase<DerivedA>& qN_ddot) {
  using std::cos;
  using std::sin;
  const FormationTerms<Scalar> t(p, q);
  const Scalar s1 = sin(q(kBeta1)), c1 = cos(q(kBeta1));
  const Scalar s2 = sin(q(kBeta2)), c2 = cos(q(kBeta2));
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelVectorT<Scalar> nu_dot = robotVelocities(p, qN_ddot);
  const Scalar v1 = nu(0), w1 = nu(1), v2 = nu(2), w2 = nu(3);
  const Scalar half(0.5);

  // The rows x_M, y_M, phi of q_ddot (eq. 4.1) and phi_dot; beta_j_ddot = omega_j_dot.
  const Scalar xdd = half * (nu_dot(0) * c1 - v1 * w1 * s1 + nu_dot(2) * c2 - v2 * w2 * s2);
  const Scalar ydd = half * (nu_dot(0) * s1 + v1 * w1 * c1 + nu_dot(2) * s2 + v2 * w2 * c2);
  const Scalar phid = half * (w1 + w2);
  const Scalar phidd = half * (nu_dot(1) + nu_dot(3));

  // The diagonal of M (generalized_dynamics.hpp) in those rows.
  const Scalar mass = p.m0 + Scalar(2) * p.m1 + Scalar(4) * p.m11;
  const Scalar beamInertia = p.I0z + p.l * p.l * (half * p.m1 + p.m11);
  const Scalar headingInertia = t.mu * p.l2 + Scalar(2) * p.m11 * p.l1 * p.l1 + p.Iz1 + Scalar(2) * p.Ix11;

  // Rows x_M, y_M, phi, beta_1, beta_2 of M q_ddot + C q_dot (eq. 3.13).
  const Scalar rx = mass * xdd + t.mu * (s1 * nu_dot(1) + s2 * nu_dot(3)) + t.mu * (c1 * w1 * w1 + c2 * w2 * w2);
  const Scalar ry = mass * ydd - t.mu * (c1 * nu_dot(1) + c2 * nu_dot(3)) + t.mu * (s1 * w1 * w1 + s2 * w2 * w2);
  const Scalar rphi = beamInertia * phidd - t.aCos * nu_dot(1) + t.bCos * nu_dot(3) - t.a * w1 * w1 + t.b * w2 * w2;
  const Scalar rb1 = t.mu * (s1 * xdd - c1 * ydd) - t.aCos * phidd + headingInertia * nu_dot(1) + t.a * phid * phid;
  const Scalar rb2 = t.mu * (s2 * xdd - c2 * ydd) + t.bCos * phidd + headingInertia * nu_dot(3) - t.b * phid * phid;

  // Back-substitution through the unit-triangular rows of J^T.
  const Scalar hl1 = half * p.l1;
  ConstraintVectorT<Scalar> lambda;
  lambda(0) = rx;
  lambda(1) = ry;
  lambda(2) = rphi;
  lambda(3) = rb1 - hl1 * (c1 * rx + s1 * ry) + half * rphi;
  lambda(4) = rb2 - hl1 * (c2 * rx + s2 * ry) + half * rphi;
  return lambda;
}

}  // namespace coopdyn
