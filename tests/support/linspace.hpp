#pragma once
// Evenly spaced output times for the integrator's tests.

#include <cstddef>
#include <vector>

namespace coopdyn_test {

/// n >= 2 points from a to b, both included.
inline std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = a + (b - a) * i / (n - 1);
  return t;
}

}  // namespace coopdyn_test
