#pragma once
/// @file inverse_dynamics.hpp
/// @brief Inverse dynamics of the pinned beam: the wheel torques of a
/// feasible motion, for each allocation of the internal force
/// (docs/model.md, "The pinned beam").
///
/// Ten force unknowns (F_1, F_2, Fx_ij, Fy_j) meet nine equations, so the
/// torques of a motion form a one-parameter family in the internal force s:
///   tau(s) = tau(0) + s w,   w = (r/2) (cos gamma_1, cos gamma_1,
///                                        -cos gamma_2, -cos gamma_2)
/// (internalForceTorque()). On the perpendicular set w = 0: the lateral wheel
/// forces carry the internal force and the torques are unique.

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/pinned/beam_frame_terms.hpp"
#include "coopdyn/pinned/kinematics.hpp"
#include "coopdyn/pinned/robot_dynamics.hpp"

namespace coopdyn {
namespace pinned {

/// How inverse dynamics chooses the internal force s.
enum class AllocationRule {
  kZeroInternalForce,  ///< s = 0: F_1 . e(phi) = F_2 . e(phi) (the grasp-matrix pseudo-inverse)
  kInternalForce,      ///< a prescribed s (N, tension positive)
  kMinimumTorque       ///< the s that minimises |tau| (s = 0 on the perpendicular set)
};

/// An allocation rule and, for kInternalForce, its internal force.
template <typename Scalar>
struct AllocationT {
  AllocationRule rule = AllocationRule::kZeroInternalForce;
  Scalar internal_force = Scalar(0);  ///< s (N, tension positive), used by kInternalForce

  static AllocationT zeroInternalForce() { return AllocationT{}; }
  static AllocationT prescribedInternalForce(const Scalar& s) {
    return AllocationT{AllocationRule::kInternalForce, s};
  }
  static AllocationT minimumTorque() { return AllocationT{AllocationRule::kMinimumTorque, Scalar(0)}; }
};
using Allocation = AllocationT<double>;

/// w (4, N m per N): the wheel torques one newton of internal force adds,
/// (r/2) (cos gamma_1, cos gamma_1, -cos gamma_2, -cos gamma_2) = T^T g.
template <typename Scalar>
WheelVectorT<Scalar> internalForceTorque(const ParametersT<Scalar>& p, const BeamFrameTermsT<Scalar>& t) {
  return wheelForces(p, pinned::feasibilityGradient(t));
}

/// The torques at zero internal force, and the internal-force direction:
/// the whole family of one motion, tau(s) = zero_internal + s * per_newton.
template <typename Scalar>
struct TorqueFamilyT {
  WheelVectorT<Scalar> zero_internal;  ///< tau(0) (N m), resistance included
  WheelVectorT<Scalar> per_newton;     ///< w (N m per N), pinned::internalForceTorque()
  bool perpendicular;                  ///< on the perpendicular set (w = 0 to rounding)

  /// The internal force (N) that the rule picks.
  Scalar internalForce(const AllocationT<Scalar>& allocation) const {
    switch (allocation.rule) {
      case AllocationRule::kInternalForce:
        return allocation.internal_force;
      case AllocationRule::kMinimumTorque:
        // argmin_s |tau(0) + s w|^2; on the perpendicular set every s gives
        // the same torques and s = 0 is the least internal force.
        return perpendicular ? Scalar(0) : Scalar(-zero_internal.dot(per_newton) / per_newton.squaredNorm());
      case AllocationRule::kZeroInternalForce:
      default:
        return Scalar(0);
    }
  }
  /// tau(s) (N m).
  WheelVectorT<Scalar> torques(const Scalar& s) const { return zero_internal + s * per_newton; }
};

/// The torque family of a feasible motion (q, q_N_dot, q_N_ddot):
/// tau(s) = T^T (K nu_dot + h + s g) + N f sign(q_N_dot) (robot_dynamics.hpp).
/// The motion must be feasible (speedResidual() and accelerationResidual()
/// zero); for other inputs the torques are those of the Newton-Euler
/// equations with the bodies' accelerations computed from nu, nu_dot as if
/// the motion were feasible.
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedA>
TorqueFamilyT<Scalar> torqueFamily(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                                   const Eigen::MatrixBase<DerivedV>& qN_dot,
                                   const Eigen::MatrixBase<DerivedA>& qN_ddot,
                                   const Scalar& width = Scalar(0)) {
  const BeamFrameTermsT<Scalar> t(q);
  const RobotInertiasT<Scalar> k(p);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelVectorT<Scalar> nu_dot = robotVelocities(p, qN_ddot);
  const WheelVectorT<Scalar> f = pinned::robotInertia(k, t) * nu_dot + pinned::robotBias(p, k, t, nu);
  return TorqueFamilyT<Scalar>{wheelForces(p, f) + rollingResistanceTorque(p, qN_dot, width),
                               pinned::internalForceTorque(p, t), t.perpendicular()};
}

/// Wheel driving torques M_ij (4, N m) of the pinned beam for a feasible
/// motion (q, q_N_dot, q_N_ddot), with the internal force the allocation
/// picks (zero internal force by default). See torqueFamily().
/// @param q generalised coordinates (9; uses phi, beta_1, beta_2)
/// @param qN_dot wheel speeds (4, rad/s), feasible
/// @param qN_ddot wheel accelerations (4, rad/s^2), feasible
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedA>
WheelVectorT<Scalar> inverseDynamics(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                                     const Eigen::MatrixBase<DerivedV>& qN_dot,
                                     const Eigen::MatrixBase<DerivedA>& qN_ddot,
                                     const AllocationT<Scalar>& allocation = AllocationT<Scalar>{},
                                     const Scalar& width = Scalar(0)) {
  const TorqueFamilyT<Scalar> family = pinned::torqueFamily(p, q, qN_dot, qN_ddot, width);
  return family.torques(family.internalForce(allocation));
}

}  // namespace pinned
}  // namespace coopdyn
