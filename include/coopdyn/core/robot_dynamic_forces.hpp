#pragma once
/// @file robot_dynamic_forces.hpp
/// @brief K nu_dot + h in robot velocities nu = (v_1, omega_1, v_2, omega_2)
/// for a formation whose pins pass no moment (the pinned beam, the pin and
/// slot; docs/model.md): each robot's yaw is decoupled from the beam, so the
/// inertia K (4x4, SPD) is zero but for the speeds' 2x2 block and the yaw
/// diagonal.

#include <Eigen/Core>

#include "coopdyn/core/inline.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

/// K nu_dot + h (4: N, N m, N, N m): the robot-space forces of the
/// accelerations nu_dot, with K read only where it is not zero (K(0,0),
/// K(0,2), K(2,0), K(2,2), K(1,1), K(3,3)). A dense 4x4 product would have K
/// formed in memory and read back as packets; written out, the ten zeros are
/// neither stored nor multiplied, and each sum keeps the order of the dense
/// product's nonzero terms, so the result is the dense product's to the last
/// bit.
template <typename Scalar, typename Derived>
COOPDYN_INLINE WheelVectorT<Scalar> robotDynamicForces(const WheelMatrixT<Scalar>& K,
                                                       const Eigen::MatrixBase<Derived>& nu_dot,
                                                       const WheelVectorT<Scalar>& h) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 4);
  const Scalar a0 = nu_dot(0), a1 = nu_dot(1), a2 = nu_dot(2), a3 = nu_dot(3);
  return WheelVectorT<Scalar>((K(0, 0) * a0 + K(0, 2) * a2) + h(0), K(1, 1) * a1 + h(1),
                              (K(2, 0) * a0 + K(2, 2) * a2) + h(2), K(3, 3) * a3 + h(3));
}

}  // namespace coopdyn
