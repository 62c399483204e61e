#pragma once
/// @file forces.hpp
/// @brief The forces of a pinned-beam motion: pin forces F_1, F_2, the
/// internal force, the wheels' longitudinal and lateral ground forces and each
/// wheel's friction demand (docs/model.md, "The pinned beam").

#include <cmath>
#include <limits>

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/pinned/beam_frame_terms.hpp"
#include "coopdyn/pinned/kinematics.hpp"

namespace coopdyn {
namespace pinned {

/// The forces of one motion at one internal force. Wheel-indexed vectors are
/// ordered as q_N: [11, 21, 12, 22] (wheel i of robot j, wheel 1 the right).
template <typename Scalar>
struct ForcesT {
  Eigen::Matrix<Scalar, 2, 1> F1;  ///< force of robot 1 on the beam at A_1 (N, world frame)
  Eigen::Matrix<Scalar, 2, 1> F2;  ///< force of robot 2 on the beam at A_2 (N, world frame)
  Scalar internal_force;           ///< s = (F_1 - F_2) . e(phi) / 2 (N, tension positive)
  WheelVectorT<Scalar> Fx;         ///< ground force on each wheel along its robot's heading e(beta_j) (N)
  Eigen::Matrix<Scalar, 2, 1> Fy;  ///< lateral ground force on robot j along n(beta_j) (N)
  WheelVectorT<Scalar> mu;         ///< friction demand |(Fx_ij, Fy_ij)| / N_ij of each wheel
};
using Forces = ForcesT<double>;

/// The least friction coefficient at which each wheel does not slip,
/// mu_ij = |(Fx_ij, Fy_ij)| / N_ij, with robot j's lateral force Fy_j shared
/// between its wheels in proportion to N_1j, N_2j (the split is statically
/// indeterminate; equally where both loads are zero). A wheel without load
/// that carries a force demands +inf; one that carries none demands 0.
template <typename Scalar>
WheelVectorT<Scalar> frictionDemand(const ParametersT<Scalar>& p, const WheelVectorT<Scalar>& Fx,
                                    const Eigen::Matrix<Scalar, 2, 1>& Fy) {
  using std::sqrt;
  WheelVectorT<Scalar> mu;
  for (int j = 0; j < 2; ++j) {
    const Scalar load = p.N(2 * j) + p.N(2 * j + 1);
    for (int i = 0; i < 2; ++i) {
      const int w = 2 * j + i;
      const Scalar share = load > Scalar(0) ? Scalar(p.N(w) / load) : Scalar(0.5);
      const Scalar lateral = share * Fy(j);
      const Scalar force = sqrt(Fx(w) * Fx(w) + lateral * lateral);
      if (p.N(w) > Scalar(0)) {
        mu(w) = force / p.N(w);
      } else {
        mu(w) = force > Scalar(0) ? Scalar(std::numeric_limits<double>::infinity()) : Scalar(0);
      }
    }
  }
  return mu;
}

/// The forces of a feasible motion (q, q_N_dot, q_N_ddot) at internal force s,
/// by Newton-Euler of the bodies (robot_dynamics.hpp): the beam's equations
/// give F_1 + F_2 and the normal part of F_1 - F_2, s gives its axial part;
/// each robot's equations along and across its heading and about A_j give
/// its ground forces. The torques tau_ij = Iz11 alpha_ij_ddot + r Fx_ij +
/// N_ij f_ij sign(alpha_ij_dot) are those of inverseDynamics() at the same s.
/// @param s internal force (N, tension positive), e.g. TorqueFamilyT::internalForce()
template <typename Scalar, typename DerivedQ, typename DerivedV, typename DerivedA>
ForcesT<Scalar> forces(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                       const Eigen::MatrixBase<DerivedV>& qN_dot, const Eigen::MatrixBase<DerivedA>& qN_ddot,
                       const Scalar& s) {
  using std::cos;
  using std::sin;
  const BeamFrameTermsT<Scalar> t(q);
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelVectorT<Scalar> a = robotVelocities(p, qN_ddot);
  const Scalar v1 = nu(0), w1 = nu(1), v2 = nu(2), w2 = nu(3);
  const Scalar half(0.5);

  // Beam: its accelerations in its own frame (e(phi), n(phi)).
  const Scalar phi_dot = pinned::beamRate(p, t, nu);
  const Scalar phi_ddot =
      (a(0) * t.s1 + v1 * t.c1 * (w1 - phi_dot) - a(2) * t.s2 - v2 * t.c2 * (w2 - phi_dot)) / p.l;
  const Scalar aMe = half * (a(0) * t.c1 - v1 * w1 * t.s1 + a(2) * t.c2 - v2 * w2 * t.s2);
  const Scalar aMn = half * (a(0) * t.s1 + v1 * w1 * t.c1 + a(2) * t.s2 + v2 * w2 * t.c2);
  const Scalar shared_e = half * p.m0 * aMe, shared_n = half * p.m0 * aMn;
  const Scalar turn = p.I0z * phi_ddot / p.l;
  const Scalar F1e = shared_e + s, F1n = shared_n + turn;
  const Scalar F2e = shared_e - s, F2n = shared_n - turn;

  // Robots: along e(beta_j), across it, and about A_j.
  const Scalar mass = p.m1 + Scalar(2) * p.m11;
  const Scalar mu = p.m1 * p.l2;
  const Scalar yaw = p.Iz1 + mu * p.l2 + Scalar(2) * p.Ix11 + Scalar(2) * p.m11 * p.l1 * p.l1;
  const Scalar c[2] = {t.c1, t.c2}, sn[2] = {t.s1, t.s2};
  const Scalar Fe[2] = {F1e, F2e}, Fn[2] = {F1n, F2n};
  ForcesT<Scalar> out;
  for (int j = 0; j < 2; ++j) {
    const Scalar v = nu(2 * j), w = nu(2 * j + 1), v_dot = a(2 * j), w_dot = a(2 * j + 1);
    const Scalar along = Fe[j] * c[j] + Fn[j] * sn[j];    // F_j . e(beta_j)
    const Scalar across = -Fe[j] * sn[j] + Fn[j] * c[j];  // F_j . n(beta_j)
    const Scalar sum = along + mass * v_dot + mu * w * w;
    const Scalar difference = (yaw * w_dot - mu * v * w) / p.l1;
    out.Fx(2 * j) = half * (sum + difference);
    out.Fx(2 * j + 1) = half * (sum - difference);
    out.Fy(j) = across + mass * v * w - mu * w_dot;
  }
  const Scalar cp = cos(q(kPhi)), sp = sin(q(kPhi));
  out.F1 << F1e * cp - F1n * sp, F1e * sp + F1n * cp;
  out.F2 << F2e * cp - F2n * sp, F2e * sp + F2n * cp;
  out.internal_force = s;
  out.mu = pinned::frictionDemand(p, out.Fx, out.Fy);
  return out;
}

}  // namespace pinned
}  // namespace coopdyn
