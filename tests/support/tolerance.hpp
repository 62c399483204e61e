#pragma once
// Tolerances per scalar type: relative errors a correct closed form meets
// with margin, and a wrong term (a missing factor 2, a sign) does not.

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace coopdyn_test {

template <typename Scalar>
struct Tolerance;

template <>
struct Tolerance<double> {
  static constexpr double relative = 1e-12;  // closed form against generic product
  static constexpr double derivative = 1e-6;  // central difference, step sqrt(eps)
};

template <>
struct Tolerance<float> {
  static constexpr double relative = 2e-5;
  static constexpr double derivative = 5e-2;
};

/// ||a - b|| / max(||b||, floor): relative error with a floor for near-zero references.
template <typename A, typename B>
double relativeError(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b, double floor = 1e-300) {
  const double den = std::max<double>(static_cast<double>(b.norm()), floor);
  return static_cast<double>((a - b).norm()) / den;
}

}  // namespace coopdyn_test
