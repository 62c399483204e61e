#pragma once
/// @file kinematics.hpp
/// @brief Kinematics of the pinned beam: the six constraints J_p q_dot = 0,
/// the feasible wheel speeds, phi_dot, q_dot and q_ddot from wheel speeds and
/// accelerations, and residuals that say how far a state is from feasible
/// (docs/model.md, "The pinned beam"; ../shared/docs/pinned-beam.md).
///
/// The constraints, with A_1,2 = M +- (l/2) e(phi) and nu = T q_N_dot =
/// (v_1, omega_1, v_2, omega_2) (robot_velocities.hpp):
///   A_j_dot = v_j e(beta_j)   (robot j's axle midpoint rolls without slip),
///   beta_j_dot = omega_j      (its heading follows its wheels).
/// The bar length is built into q, so no holonomic row is needed. Both
/// constraints together hold exactly when
///   g . nu = v_1 cos(beta_1 - phi) - v_2 cos(beta_2 - phi) = 0
/// (the robots' speeds along the beam agree), with
///   phi_dot = (v_1 sin(beta_1 - phi) - v_2 sin(beta_2 - phi)) / l,
///   M_dot   = (v_1 e(beta_1) + v_2 e(beta_2)) / 2.
/// Three degrees of freedom, four on the perpendicular set where
/// cos(beta_1 - phi) = cos(beta_2 - phi) = 0 (the abreast formation).

#include <cmath>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/pinned/beam_frame_terms.hpp"

namespace coopdyn {
namespace pinned {

constexpr int kNumConstraints = 6;  ///< rows of J_p: per robot lateral, longitudinal, heading

template <typename Scalar>
using ConstraintJacobianT = Eigen::Matrix<Scalar, kNumConstraints, kNumCoordinates>;  ///< J_p
template <typename Scalar>
using ConstraintVectorT = Eigen::Matrix<Scalar, kNumConstraints, 1>;  ///< J_p q_dot
using ConstraintJacobian = ConstraintJacobianT<double>;
using ConstraintVector = ConstraintVectorT<double>;

/// The feasibility gradient g (4) in robot velocities: g . nu = 0 on every
/// motion of the pinned beam; g = (cos gamma_1, 0, -cos gamma_2, 0).
template <typename Scalar>
WheelVectorT<Scalar> feasibilityGradient(const BeamFrameTermsT<Scalar>& t) {
  WheelVectorT<Scalar> g;
  g << t.c1, Scalar(0), -t.c2, Scalar(0);
  return g;
}

/// phi_dot (rad/s) from robot velocities nu: (v_1 s_1 - v_2 s_2) / l.
template <typename Scalar, typename Derived>
Scalar beamRate(const ParametersT<Scalar>& p, const BeamFrameTermsT<Scalar>& t,
                const Eigen::MatrixBase<Derived>& nu) {
  return (nu(0) * t.s1 - nu(2) * t.s2) / p.l;
}

/// phi_dot (rad/s) of the pinned beam at (q, q_N_dot).
template <typename Scalar, typename DerivedQ, typename DerivedV>
Scalar beamRate(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                const Eigen::MatrixBase<DerivedV>& qN_dot) {
  return pinned::beamRate(p, BeamFrameTermsT<Scalar>(q), robotVelocities(p, qN_dot));
}

/// The speed residual g . nu = v_1 cos(beta_1 - phi) - v_2 cos(beta_2 - phi)
/// (m/s): the rate at which the wheel speeds q_N_dot would stretch the beam;
/// zero exactly for feasible wheel speeds.
template <typename Scalar, typename DerivedQ, typename DerivedV>
Scalar speedResidual(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                     const Eigen::MatrixBase<DerivedV>& qN_dot) {
  const BeamFrameTermsT<Scalar> t(q);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  return nu(0) * t.c1 - nu(2) * t.c2;
}

/// The right-hand side b (m/s^2) of the acceleration-level feasibility
/// condition g . nu_dot = b, from d/dt (g . nu) = 0:
/// b = v_1 s_1 (omega_1 - phi_dot) - v_2 s_2 (omega_2 - phi_dot).
template <typename Scalar, typename Derived>
Scalar feasibilityBias(const ParametersT<Scalar>& p, const BeamFrameTermsT<Scalar>& t,
                       const Eigen::MatrixBase<Derived>& nu) {
  const Scalar phi_dot = pinned::beamRate(p, t, nu);
  return nu(0) * t.s1 * (nu(1) - phi_dot) - nu(2) * t.s2 * (nu(3) - phi_dot);
}

/// The acceleration residual g . nu_dot - b (m/s^2): zero exactly when the
/// wheel accelerations q_N_ddot keep feasible wheel speeds feasible.
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedA>
Scalar accelerationResidual(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                            const Eigen::MatrixBase<DerivedV>& qN_dot,
                            const Eigen::MatrixBase<DerivedA>& qN_ddot) {
  const BeamFrameTermsT<Scalar> t(q);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelVectorT<Scalar> nu_dot = robotVelocities(p, qN_ddot);
  return pinned::feasibilityGradient(t).dot(nu_dot) - pinned::feasibilityBias(p, t, nu);
}

/// The feasible wheel speeds nearest to q_N_dot (4, rad/s, Euclidean in wheel
/// speeds): q_N_dot minus its component along T^T g. On the perpendicular set
/// every wheel speed is feasible and q_N_dot is returned unchanged.
template <typename Scalar, typename DerivedQ, typename DerivedV>
WheelVectorT<Scalar> feasibleWheelSpeeds(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                                         const Eigen::MatrixBase<DerivedV>& qN_dot) {
  const BeamFrameTermsT<Scalar> t(q);
  const WheelVectorT<Scalar> w = wheelForces(p, pinned::feasibilityGradient(t));  // residual = w . q_N_dot
  const WheelVectorT<Scalar> u = qN_dot;
  if (t.perpendicular()) return u;
  return u - w * (w.dot(u) / w.squaredNorm());
}

/// q_dot (9) of the pinned beam from wheel speeds: M_dot = (v_1 e(beta_1) +
/// v_2 e(beta_2))/2, phi_dot of beamRate(), beta_j_dot = omega_j, and the
/// wheel rates themselves. For feasible q_N_dot, J_p q_dot = 0; otherwise
/// A_j_dot = v_j e(beta_j) -+ (g . nu / 2) e(phi) (the speed residual shared
/// between the ends).
template <typename Scalar, typename DerivedQ, typename DerivedV>
ConfigurationT<Scalar> generalizedVelocity(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                                           const Eigen::MatrixBase<DerivedV>& qN_dot) {
  using std::cos;
  using std::sin;
  const BeamFrameTermsT<Scalar> t(q);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const Scalar half(0.5);
  ConfigurationT<Scalar> qd;
  qd(kXM) = half * (nu(0) * cos(q(kBeta1)) + nu(2) * cos(q(kBeta2)));
  qd(kYM) = half * (nu(0) * sin(q(kBeta1)) + nu(2) * sin(q(kBeta2)));
  qd(kPhi) = pinned::beamRate(p, t, nu);
  qd(kBeta1) = nu(1);
  qd(kBeta2) = nu(3);
  qd(kAlpha11) = qN_dot(kWheel11);
  qd(kAlpha21) = qN_dot(kWheel21);
  qd(kAlpha12) = qN_dot(kWheel12);
  qd(kAlpha22) = qN_dot(kWheel22);
  return qd;
}

/// q_ddot (9) of the pinned beam along a motion with wheel speeds q_N_dot
/// and accelerations q_N_ddot: the time derivative of generalizedVelocity().
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedA>
ConfigurationT<Scalar> generalizedAcceleration(const ParametersT<Scalar>& p,
                                               const Eigen::MatrixBase<DerivedQ>& q,
                                               const Eigen::MatrixBase<DerivedV>& qN_dot,
                                               const Eigen::MatrixBase<DerivedA>& qN_ddot) {
  using std::cos;
  using std::sin;
  const BeamFrameTermsT<Scalar> t(q);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelVectorT<Scalar> a = robotVelocities(p, qN_ddot);
  const Scalar half(0.5);
  const Scalar cb1 = cos(q(kBeta1)), sb1 = sin(q(kBeta1));
  const Scalar cb2 = cos(q(kBeta2)), sb2 = sin(q(kBeta2));
  const Scalar phi_dot = pinned::beamRate(p, t, nu);
  const Scalar gamma1_dot = nu(1) - phi_dot, gamma2_dot = nu(3) - phi_dot;
  ConfigurationT<Scalar> qdd;
  // d/dt (v e(beta)) = v_dot e(beta) + v omega n(beta), n = (-sin, cos).
  qdd(kXM) = half * (a(0) * cb1 - nu(0) * nu(1) * sb1 + a(2) * cb2 - nu(2) * nu(3) * sb2);
  qdd(kYM) = half * (a(0) * sb1 + nu(0) * nu(1) * cb1 + a(2) * sb2 + nu(2) * nu(3) * cb2);
  qdd(kPhi) = (a(0) * t.s1 + nu(0) * t.c1 * gamma1_dot - a(2) * t.s2 - nu(2) * t.c2 * gamma2_dot) / p.l;
  qdd(kBeta1) = a(1);
  qdd(kBeta2) = a(3);
  qdd(kAlpha11) = qN_ddot(kWheel11);
  qdd(kAlpha21) = qN_ddot(kWheel21);
  qdd(kAlpha12) = qN_ddot(kWheel12);
  qdd(kAlpha22) = qN_ddot(kWheel22);
  return qdd;
}

/// The constraint Jacobian J_p(q) (6x9), J_p q_dot = 0 on every motion of the
/// pinned beam. Rows, for robot j = 1, 2 (s = +1 for robot 1, -1 for robot 2):
///   lateral:      A_j_dot . n(beta_j) = 0
///   longitudinal: A_j_dot . e(beta_j) - r (alpha_1j_dot + alpha_2j_dot)/2 = 0
///   heading:      beta_j_dot - r (alpha_1j_dot - alpha_2j_dot)/(2 l1) = 0
/// with A_j_dot = M_dot + s (l/2) phi_dot n(phi). Rank 6, except on the
/// perpendicular set, where it is 5 (the two lateral rows' phi entries vanish
/// with their x, y entries then parallel).
template <typename Scalar, typename Derived>
ConstraintJacobianT<Scalar> constraintJacobian(const ParametersT<Scalar>& p,
                                               const Eigen::MatrixBase<Derived>& q) {
  using std::cos;
  using std::sin;
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 9);
  const BeamFrameTermsT<Scalar> t(q);
  const Scalar cb1 = cos(q(kBeta1)), sb1 = sin(q(kBeta1));
  const Scalar cb2 = cos(q(kBeta2)), sb2 = sin(q(kBeta2));
  const Scalar hl = p.l / Scalar(2), hr = p.r / Scalar(2), k = p.r / (Scalar(2) * p.l1);
  ConstraintJacobianT<Scalar> J = ConstraintJacobianT<Scalar>::Zero();
  // n(phi) . n(beta_j) = cos gamma_j, n(phi) . e(beta_j) = sin gamma_j.
  J(0, kXM) = -sb1;
  J(0, kYM) = cb1;
  J(0, kPhi) = hl * t.c1;
  J(1, kXM) = cb1;
  J(1, kYM) = sb1;
  J(1, kPhi) = hl * t.s1;
  J(1, kAlpha11) = J(1, kAlpha21) = -hr;
  J(2, kBeta1) = Scalar(1);
  J(2, kAlpha11) = -k;
  J(2, kAlpha21) = k;
  J(3, kXM) = -sb2;
  J(3, kYM) = cb2;
  J(3, kPhi) = -hl * t.c2;
  J(4, kXM) = cb2;
  J(4, kYM) = sb2;
  J(4, kPhi) = -hl * t.s2;
  J(4, kAlpha12) = J(4, kAlpha22) = -hr;
  J(5, kBeta2) = Scalar(1);
  J(5, kAlpha12) = -k;
  J(5, kAlpha22) = k;
  return J;
}

/// J_p(q) q_dot (6, m/s and rad/s): how far a generalised velocity is from
/// the pinned beam's constraints (rows as in constraintJacobian()).
template <typename Scalar, typename DerivedQ, typename DerivedV>
ConstraintVectorT<Scalar> constraintResidual(const ParametersT<Scalar>& p,
                                             const Eigen::MatrixBase<DerivedQ>& q,
                                             const Eigen::MatrixBase<DerivedV>& q_dot) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedV, 9);
  return pinned::constraintJacobian(p, q) * q_dot;
}

}  // namespace pinned
}  // namespace coopdyn
