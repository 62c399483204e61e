#pragma once
/// @file linearization.hpp
/// @brief The state-space form of the forward dynamics and its Jacobians
/// for MPC and LQR: x_dot = f(x, tau), A = df/dx, B = df/dtau, by
/// automatic differentiation through the templated core.
///
/// The state is x = (q (9), q_N_dot (4)) and
/// f(x, tau) = (D(q) q_N_dot (eq. 2.3), forwardDynamics(q, q_N_dot, tau) (eq. 4.4)).
/// The Jacobians use Eigen's AutoDiffScalar with a fixed-size derivative
/// vector of 17 (13 states and 4 torques): one pass of the same code that
/// computes f, no heap, no step size to choose. Rolling resistance with
/// width = 0 (exact sign) contributes nothing to A away from zero wheel
/// speed and is not differentiable at it; with width > 0 it contributes
/// d tanh(w / width)/dw.

#include <unsupported/Eigen/AutoDiff>

#include "coopdyn/paper/forward_dynamics.hpp"
#include "coopdyn/paper/kinematics.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/types.hpp"

namespace coopdyn {

constexpr int kPlantStateSize = kNumCoordinates + kNumWheels;  ///< 13

template <typename Scalar>
using PlantStateT = Eigen::Matrix<Scalar, kPlantStateSize, 1>;  ///< x = (q, q_N_dot) (13)
template <typename Scalar>
using PlantStateMatrixT = Eigen::Matrix<Scalar, kPlantStateSize, kPlantStateSize>;  ///< A (13x13)
template <typename Scalar>
using PlantInputMatrixT = Eigen::Matrix<Scalar, kPlantStateSize, kNumWheels>;  ///< B (13x4)
using PlantState = PlantStateT<double>;

/// x_dot = f(x, tau) (13): (q_dot = D(q) q_N_dot, q_N_ddot), eq. 2.3 and 4.4.
/// Allocation-free; works for any scalar the core accepts (double, float,
/// AutoDiffScalar).
/// @param x state (q (9), q_N_dot (4, rad/s))
/// @param tau wheel torques (4, N m)
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
template <typename Scalar, typename DerivedX, typename DerivedT>
PlantStateT<Scalar> plantStateDerivative(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedX>& x,
                                         const Eigen::MatrixBase<DerivedT>& tau,
                                         const Scalar& width = Scalar(0)) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedX, kPlantStateSize);
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedT, 4);
  const ConfigurationT<Scalar> q = x.template head<kNumCoordinates>();
  const WheelVectorT<Scalar> qN_dot = x.template tail<kNumWheels>();
  PlantStateT<Scalar> xd;
  xd.template head<kNumCoordinates>() = generalizedVelocity(p, q, qN_dot);
  xd.template tail<kNumWheels>() = forwardDynamics(p, q, qN_dot, tau, width);
  return xd;
}

/// The linearisation of x_dot = f(x, tau) at (x, tau).
template <typename Scalar>
struct LinearizationT {
  PlantStateT<Scalar> f;        ///< f(x, tau) (13)
  PlantStateMatrixT<Scalar> A;  ///< df/dx (13x13)
  PlantInputMatrixT<Scalar> B;  ///< df/dtau (13x4; rad/s^2 per N m in the last 4 rows)
};
using Linearization = LinearizationT<double>;

/// f, A = df/dx and B = df/dtau at (x, tau) by forward-mode automatic
/// differentiation of plantStateDerivative() (fixed-size, allocation-free).
/// x_dot ~ f + A (x' - x) + B (tau' - tau) near (x, tau).
/// @param x state (q (9), q_N_dot (4))
/// @param tau wheel torques (4, N m)
/// @param width rolling-resistance regularisation (rad/s), 0 = exact sign
template <typename Scalar, typename DerivedX, typename DerivedT>
LinearizationT<Scalar> linearizeDynamics(const ParametersT<Scalar>& p, const Eigen::MatrixBase<DerivedX>& x,
                                         const Eigen::MatrixBase<DerivedT>& tau,
                                         const Scalar& width = Scalar(0)) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedX, kPlantStateSize);
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedT, 4);
  constexpr int kVariables = kPlantStateSize + kNumWheels;
  using Derivatives = Eigen::Matrix<Scalar, kVariables, 1>;
  using AD = Eigen::AutoDiffScalar<Derivatives>;
  PlantStateT<AD> xa;
  for (int i = 0; i < kPlantStateSize; ++i) xa(i) = AD(x(i), kVariables, i);
  WheelVectorT<AD> ta;
  for (int i = 0; i < kNumWheels; ++i) ta(i) = AD(tau(i), kVariables, kPlantStateSize + i);
  const PlantStateT<AD> fa = plantStateDerivative(p.template cast<AD>(), xa, ta, AD(width));
  LinearizationT<Scalar> out;
  for (int i = 0; i < kPlantStateSize; ++i) {
    out.f(i) = fa(i).value();
    // An entry that does not depend on any variable may carry an empty
    // derivative vector in general AutoDiffScalar code; with a fixed size it
    // is zero-filled, so every row is complete.
    out.A.row(i) = fa(i).derivatives().template head<kPlantStateSize>().transpose();
    out.B.row(i) = fa(i).derivatives().template tail<kNumWheels>().transpose();
  }
  return out;
}

}  // namespace coopdyn
