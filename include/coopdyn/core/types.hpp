#pragma once
/// @file types.hpp
/// @brief Fixed-size Eigen types and coordinate indices of the model.
///
/// Generalised coordinates (docs/model.md, "Coordinates"):
///   q = [x_M, y_M, phi, beta_1, alpha_11, alpha_21, beta_2, alpha_12, alpha_22]
/// Controllable coordinates: q_N = [alpha_11, alpha_21, alpha_12, alpha_22].

#include <Eigen/Core>

namespace coopdyn {

/// Indices into q (9).
enum Coordinate : int {
  kXM = 0,
  kYM = 1,
  kPhi = 2,
  kBeta1 = 3,
  kAlpha11 = 4,
  kAlpha21 = 5,
  kBeta2 = 6,
  kAlpha12 = 7,
  kAlpha22 = 8
};

/// Indices into q_N (4): wheel i of robot j, wheel 1 right, wheel 2 left.
enum Wheel : int { kWheel11 = 0, kWheel21 = 1, kWheel12 = 2, kWheel22 = 3 };

constexpr int kNumCoordinates = 9;
constexpr int kNumWheels = 4;
constexpr int kNumConstraints = 5;

template <typename Scalar>
using ConfigurationT = Eigen::Matrix<Scalar, kNumCoordinates, 1>;  ///< q or q_dot or q_ddot
template <typename Scalar>
using WheelVectorT = Eigen::Matrix<Scalar, kNumWheels, 1>;  ///< q_N, torques, Q_N
template <typename Scalar>
using ConstraintVectorT = Eigen::Matrix<Scalar, kNumConstraints, 1>;  ///< lambda
template <typename Scalar>
using KinematicMatrixT = Eigen::Matrix<Scalar, kNumCoordinates, kNumWheels>;  ///< D, D_dot
template <typename Scalar>
using ConstraintJacobianT = Eigen::Matrix<Scalar, kNumConstraints, kNumCoordinates>;  ///< J
template <typename Scalar>
using GeneralizedMatrixT = Eigen::Matrix<Scalar, kNumCoordinates, kNumCoordinates>;  ///< M, C
template <typename Scalar>
using WheelMatrixT = Eigen::Matrix<Scalar, kNumWheels, kNumWheels>;  ///< M_N, C_N

using Configuration = ConfigurationT<double>;
using WheelVector = WheelVectorT<double>;
using ConstraintVector = ConstraintVectorT<double>;
using KinematicMatrix = KinematicMatrixT<double>;
using ConstraintJacobian = ConstraintJacobianT<double>;
using GeneralizedMatrix = GeneralizedMatrixT<double>;
using WheelMatrix = WheelMatrixT<double>;

}  // namespace coopdyn
