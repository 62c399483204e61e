#pragma once
/// @file scalar.hpp
/// @brief The few scalar operations coopdyn needs beyond Eigen, written so
/// they work for double, float and Eigen's AutoDiffScalar alike.

#include <cmath>
#include <type_traits>

namespace coopdyn {

/// The plain value of a scalar: itself for arithmetic types, the value part
/// (recursively) for automatic-differentiation scalars with `.value()`.
template <typename Scalar>
double scalarValue(const Scalar& x) {
  if constexpr (std::is_arithmetic_v<Scalar>) {
    return static_cast<double>(x);
  } else {
    return scalarValue(x.value());
  }
}

}  // namespace coopdyn
