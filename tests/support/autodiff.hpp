#pragma once
// Automatic-differentiation scalars (Eigen's AutoDiffScalar, fixed-size so
// no heap is used) and the helpers the derivative tests share.

#include <unsupported/Eigen/AutoDiff>

#include "coopdyn/core/types.hpp"

namespace coopdyn_test {

/// Derivative with respect to one variable (time along a motion).
using TimeAD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
/// Derivatives with respect to the nine generalised velocities or coordinates.
using Grad9AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 9, 1>>;
/// Nested: derivatives w.r.t. nine variables whose values carry a time derivative.
using NestedAD = Eigen::AutoDiffScalar<Eigen::Matrix<TimeAD, 9, 1>>;

/// x + t x_dot as a function of t at t = 0: value x, time derivative x_dot.
template <int N>
Eigen::Matrix<TimeAD, N, 1> alongTime(const Eigen::Matrix<double, N, 1>& x,
                                      const Eigen::Matrix<double, N, 1>& x_dot) {
  Eigen::Matrix<TimeAD, N, 1> out;
  for (int i = 0; i < N; ++i) {
    out(i) = TimeAD(x(i), Eigen::Matrix<double, 1, 1>::Constant(x_dot(i)));
  }
  return out;
}

/// The time derivatives of a matrix of TimeAD entries.
template <typename Derived>
Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime> timeDerivative(
    const Eigen::MatrixBase<Derived>& m) {
  Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime> out;
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) out(i, j) = m(i, j).derivatives()(0);
  return out;
}

/// The values of a matrix of autodiff entries.
template <typename Derived>
Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime> valueOf(
    const Eigen::MatrixBase<Derived>& m) {
  Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime> out;
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) out(i, j) = m(i, j).value();
  return out;
}

/// A vector of Grad9AD seeded as the nine independent variables.
inline Eigen::Matrix<Grad9AD, 9, 1> independent9(const coopdyn::Configuration& x) {
  Eigen::Matrix<Grad9AD, 9, 1> out;
  for (int i = 0; i < 9; ++i) out(i) = Grad9AD(x(i), 9, i);
  return out;
}

/// A vector of Grad9AD constants (zero derivatives).
inline Eigen::Matrix<Grad9AD, 9, 1> constant9(const coopdyn::Configuration& x) {
  Eigen::Matrix<Grad9AD, 9, 1> out;
  for (int i = 0; i < 9; ++i) out(i) = Grad9AD(x(i), Eigen::Matrix<double, 9, 1>::Zero());
  return out;
}

}  // namespace coopdyn_test
