#pragma once
/// @file energy.hpp
/// @brief Kinetic energy of the pinned beam (eq. 3.8 on its constraints).

#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/pinned/beam_frame_terms.hpp"
#include "coopdyn/pinned/robot_dynamics.hpp"

namespace coopdyn {
namespace pinned {

/// E = nu^T K nu / 2 (J): eq. 3.8 along q_dot = generalizedVelocity(q, q_N_dot)
/// of the pinned beam (kinematics.hpp).
template <typename Scalar, typename DerivedQ, typename DerivedV>
Scalar kineticEnergy(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedQ>& q,
                     const Eigen::MatrixBase<DerivedV>& qN_dot) {
  const WheelVectorT<Scalar> nu = robotVelocities(p, qN_dot);
  const WheelMatrixT<Scalar> K = pinned::robotInertia(RobotInertiasT<Scalar>(p), BeamFrameTermsT<Scalar>(q));
  return nu.dot(K * nu) / Scalar(2);
}

}  // namespace pinned
}  // namespace coopdyn
