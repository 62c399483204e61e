#pragma once
/// @file forward_dynamics.hpp
/// @brief Forward dynamics of the pinned beam: the unique wheel accelerations
/// and internal force under given torques, through the perpendicular set
/// (docs/model.md, "The pinned beam").

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/pinned/beam_frame_terms.hpp"
#include "coopdyn/pinned/kinematics.hpp"
#include "coopdyn/pinned/robot_dynamics.hpp"

namespace coopdyn {
namespace pinned {

/// Wheel accelerations and the internal force that produces them.
template <typename Scalar>
struct ForwardSolutionT {
  WheelVectorT<Scalar> qN_ddot;  ///< wheel accelerations (4, rad/s^2)
  Scalar internal_force;         ///< s (N, tension positive); 0 on the perpendicular set
  bool perpendicular;            ///< the state is on the perpendicular set
};
using ForwardSolution = ForwardSolutionT<double>;

/// Solves K nu_dot + s g = T^-T Q_N - h, g . nu_dot = b - k (g . nu) for
/// nu_dot and s (robot_dynamics.hpp), and returns q_N_ddot = T^-1 nu_dot.
///
/// The yaw rows are decoupled (a pin passes no moment). The speeds' 2x2
/// block K_v meets the one feasibility row g_v = (cos gamma_1, -cos gamma_2):
/// with u = K_v^-1 r and y = K_v^-1 g_v, s = (g_v . u - b) / (g_v . y) and
/// v_dot = u - s y, the Udwadia-Kalaba solution. On the perpendicular set
/// g_v = 0: the row is void, the pseudo-inverse gives s = 0 and the
/// accelerations are the unconstrained ones, so no KKT matrix is inverted
/// where it is singular. Near the set s grows like 1/|g_v| when the speeds
/// disagree along the beam: the beam resists being stretched.
/// @param tau wheel driving torques M_ij (4, N m)
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
/// @param stabilization k (1/s) >= 0: Baumgarte's term that makes a speed
///        residual g . nu decay as exp(-k t) instead of persisting; 0 keeps
///        the exact acceleration-level condition (use it for inverse checks)
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedT>
ForwardSolutionT<Scalar> forwardDynamicsSolution(const ParametersT<Scalar>& p,
                                                 const Eigen::MatrixBase<DerivedQ>& q,
                                                 const Eigen::MatrixBase<DerivedV>& qN_dot,
                                                 const Eigen::MatrixBase<DerivedT>& tau,
                                                 const Scalar& width = Scalar(0),
                                                 const Scalar& stabilization = Scalar(0)) {
  const BeamFrameTermsT<Scalar> t(q);
  const RobotInertiasT<Scalar> k(p);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelVectorT<Scalar> rhs =
      robotForces(p, projectedGeneralizedForces(p, qN_dot, tau, width)) - pinned::robotBias(p, k, t, nu);
  const WheelMatrixT<Scalar> K = pinned::robotInertia(k, t);

  WheelVectorT<Scalar> nu_dot;
  nu_dot(1) = rhs(1) / k.yaw;
  nu_dot(3) = rhs(3) / k.yaw;
  // The 2x2 speed block by Cramer's rule (K_v is SPD: its diagonal holds the
  // robots' own masses, its coupling only the beam's).
  const Scalar K00 = K(0, 0), K02 = K(0, 2), K22 = K(2, 2);
  const Scalar inverseDet = Scalar(1) / (K00 * K22 - K02 * K02);
  const Scalar u0 = (K22 * rhs(0) - K02 * rhs(2)) * inverseDet;
  const Scalar u2 = (K00 * rhs(2) - K02 * rhs(0)) * inverseDet;
  ForwardSolutionT<Scalar> out;
  out.perpendicular = t.perpendicular();
  out.internal_force = Scalar(0);
  if (out.perpendicular) {
    nu_dot(0) = u0;
    nu_dot(2) = u2;
  } else {
    const Scalar g0 = t.c1, g2 = -t.c2;
    const Scalar y0 = (K22 * g0 - K02 * g2) * inverseDet;
    const Scalar y2 = (K00 * g2 - K02 * g0) * inverseDet;
    const Scalar b = pinned::feasibilityBias(p, t, nu) - stabilization * (nu(0) * t.c1 - nu(2) * t.c2);
    out.internal_force = (g0 * u0 + g2 * u2 - b) / (g0 * y0 + g2 * y2);
    nu_dot(0) = u0 - out.internal_force * y0;
    nu_dot(2) = u2 - out.internal_force * y2;
  }
  out.qN_ddot = wheelSpeeds(p, nu_dot);
  return out;
}

/// Wheel accelerations q_N_ddot (4, rad/s^2) of the pinned beam under torques
/// tau at (q, q_N_dot); see forwardDynamicsSolution().
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedT>
WheelVectorT<Scalar> forwardDynamics(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                                     const Eigen::MatrixBase<DerivedV>& qN_dot,
                                     const Eigen::MatrixBase<DerivedT>& tau, const Scalar& width = Scalar(0),
                                     const Scalar& stabilization = Scalar(0)) {
  return pinned::forwardDynamicsSolution(p, q, qN_dot, tau, width, stabilization).qN_ddot;
}

}  // namespace pinned
}  // namespace coopdyn
