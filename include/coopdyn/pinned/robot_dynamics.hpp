#pragma once
/// @file robot_dynamics.hpp
/// @brief The pinned beam's equations of motion in robot velocities
/// nu = (v_1, omega_1, v_2, omega_2), from Newton-Euler of the bodies
/// (docs/model.md, "The pinned beam"):
///
///     T^-T (tau - resistance) = K nu_dot + h(nu) + s g,    g . nu_dot = b,
///
/// with K (4x4, SPD) the inertia in robot velocities, h the velocity-product
/// forces, s the internal (axial) force of the beam (N, tension positive), g
/// the feasibility gradient (kinematics.hpp) and b its bias. K and h are
/// exactly the Lagrangian ones of E = nu^T K nu / 2 (eq. 3.8 on the pinned
/// constraints): the tests check them against eq. 3.8 projected on the null
/// space of J_p by automatic differentiation.
///
/// The derivation, per body:
/// - beam: m0 M_ddot = F_1 + F_2 and I0z phi_ddot = (l/2) e(phi) x (F_1 - F_2),
///   so F_1,2 = m0 M_ddot / 2 +- (I0z phi_ddot / l) n(phi) +- s e(phi);
/// - robot j (frame and wheels, spin aside): -F_j at A_j, its wheels'
///   longitudinal forces, sum Sigma_j and yaw moment l1 (Fx_1j - Fx_2j) about
///   A_j, and a lateral force along n(beta_j), which has no moment about A_j;
///   along e(beta_j): Sigma_j = F_j . e(beta_j) + (m1 + 2 m11) v_j_dot +
///   m1 l2 omega_j^2; about A_j: l1 (Fx_1j - Fx_2j) = J_h omega_j_dot -
///   m1 l2 v_j omega_j with J_h = Iz1 + m1 l2^2 + 2 Ix11 + 2 m11 l1^2;
/// - wheel ij's spin: Iz11 alpha_ij_ddot = tau_ij - r Fx_ij - N_ij f_ij sign.
/// A pin passes no moment, so each robot's yaw is decoupled from the beam:
/// K is diagonal in omega_1, omega_2.
///
/// These are the building blocks at given BeamFrameTermsT: PinnedStateT
/// (pinned_model.hpp) evaluates each once per state.

#include <type_traits>

#include "coopdyn/core/inline.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/pinned/beam_frame_terms.hpp"

namespace coopdyn {
namespace pinned {

/// The feasibility gradient g (4) in robot velocities: g . nu = 0 on every
/// motion of the pinned beam; g = (cos gamma_1, 0, -cos gamma_2, 0).
template <typename Scalar>
COOPDYN_INLINE WheelVectorT<Scalar> feasibilityGradient(const BeamFrameTermsT<Scalar>& t) {
  return WheelVectorT<Scalar>(t.c1, Scalar(0), -t.c2, Scalar(0));
}

/// phi_dot (rad/s) from robot velocities nu: (v_1 s_1 - v_2 s_2) / l.
template <typename Scalar, typename Derived>
COOPDYN_INLINE Scalar beamRate(const ParametersT<Scalar>& p, const BeamFrameTermsT<Scalar>& t,
                               const Eigen::MatrixBase<Derived>& nu) {
  return (nu(0) * t.s1 - nu(2) * t.s2) / p.l;
}

/// The right-hand side b (m/s^2) of the acceleration-level feasibility
/// condition g . nu_dot = b, from d/dt (g . nu) = 0:
/// b = v_1 s_1 (omega_1 - phi_dot) - v_2 s_2 (omega_2 - phi_dot).
template <typename Scalar, typename Derived>
COOPDYN_INLINE Scalar feasibilityBias(const ParametersT<Scalar>& p, const BeamFrameTermsT<Scalar>& t,
                                      const Eigen::MatrixBase<Derived>& nu) {
  const Scalar phi_dot = pinned::beamRate(p, t, nu);
  return nu(0) * t.s1 * (nu(1) - phi_dot) - nu(2) * t.s2 * (nu(3) - phi_dot);
}

/// w (4, N m per N): the wheel torques one newton of internal force adds,
/// (r/2) (cos gamma_1, cos gamma_1, -cos gamma_2, -cos gamma_2) = T^T g.
template <typename Scalar>
WheelVectorT<Scalar> internalForceTorque(const ParametersT<Scalar>& p, const BeamFrameTermsT<Scalar>& t) {
  return wheelForces(p, pinned::feasibilityGradient(t));
}

/// The constant inertias of the pinned model (kg, kg m^2).
template <typename Scalar>
struct RobotInertiasT {
  Scalar translation;  ///< m1 + 2 m11 + 2 Iz11 / r^2: a robot's mass along its heading, wheel spin included
  Scalar yaw;          ///< J_h + 2 Iz11 l1^2 / r^2: a robot's yaw inertia about A_j, wheel spin included
  Scalar beamHalf;     ///< m0 / 4: the beam's mass seen by each speed through M_dot = (v_1 e_1 + v_2 e_2)/2
  Scalar beamTurn;     ///< I0z / l^2: the beam's inertia seen through phi_dot = (v_1 s_1 - v_2 s_2)/l
  Scalar mu;           ///< m1 l2 (kg m)

  /// The robots' inertia terms of the parameters p (valid).
  explicit RobotInertiasT(const ParametersT<Scalar>& p) noexcept(std::is_floating_point<Scalar>::value) {
    const Scalar spin = Scalar(2) * p.Iz11 / (p.r * p.r);
    translation = p.m1 + Scalar(2) * p.m11 + spin;
    yaw = p.Iz1 + p.m1 * p.l2 * p.l2 + Scalar(2) * p.Ix11 + Scalar(2) * p.m11 * p.l1 * p.l1 +
          spin * p.l1 * p.l1;
    beamHalf = p.m0 / Scalar(4);
    beamTurn = p.I0z / (p.l * p.l);
    mu = p.m1 * p.l2;
  }
};
using RobotInertias = RobotInertiasT<double>;

/// K(q) (4x4, SPD): the pinned beam's inertia in robot velocities,
/// E = nu^T K nu / 2 on its constraints. Zero but for the diagonal and the
/// v_1-v_2 coupling through the beam:
///   K(0,0) = translation + m0/4 + (I0z/l^2) s_1^2, K(2,2) likewise with s_2,
///   K(0,2) = (m0/4) cos(beta_1 - beta_2) - (I0z/l^2) s_1 s_2,
///   K(1,1) = K(3,3) = yaw.
template <typename Scalar>
COOPDYN_INLINE WheelMatrixT<Scalar> robotInertia(const RobotInertiasT<Scalar>& k,
                                                 const BeamFrameTermsT<Scalar>& t) {
  WheelMatrixT<Scalar> K = WheelMatrixT<Scalar>::Zero();
  K(0, 0) = k.translation + k.beamHalf + k.beamTurn * t.s1 * t.s1;
  K(2, 2) = k.translation + k.beamHalf + k.beamTurn * t.s2 * t.s2;
  K(0, 2) = K(2, 0) = k.beamHalf * t.cosDelta - k.beamTurn * t.s1 * t.s2;
  K(1, 1) = K(3, 3) = k.yaw;
  return K;
}

/// h(q, nu) (4: N, N m, N, N m): the velocity-product forces in robot
/// velocities. nu . h = nu^T K_dot nu / 2 for every nu, so the power balance
/// tau . q_N_dot = dE/dt + resistance power holds on every motion.
template <typename Scalar, typename Derived>
COOPDYN_INLINE WheelVectorT<Scalar> robotBias(const ParametersT<Scalar>& p, const RobotInertiasT<Scalar>& k,
                                              const BeamFrameTermsT<Scalar>& t,
                                              const Eigen::MatrixBase<Derived>& nu) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 4);
  const Scalar v1 = nu(0), w1 = nu(1), v2 = nu(2), w2 = nu(3);
  const Scalar phi_dot = pinned::beamRate(p, t, nu);
  // The velocity part of l phi_ddot: d/dt (v_1 s_1 - v_2 s_2) at constant speeds.
  const Scalar turn = k.beamTurn * (v1 * t.c1 * (w1 - phi_dot) - v2 * t.c2 * (w2 - phi_dot));
  WheelVectorT<Scalar> h;
  h(0) = k.beamHalf * t.sinDelta * v2 * w2 + t.s1 * turn + k.mu * w1 * w1;
  h(1) = -k.mu * v1 * w1;
  h(2) = -k.beamHalf * t.sinDelta * v1 * w1 - t.s2 * turn + k.mu * w2 * w2;
  h(3) = -k.mu * v2 * w2;
  return h;
}

}  // namespace pinned
}  // namespace coopdyn
