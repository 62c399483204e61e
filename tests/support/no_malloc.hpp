#pragma once
// Allocation checks that work in every build type. Include this first, before
// any Eigen header, in a test executable of its own.
//
// EIGEN_RUNTIME_NO_MALLOC makes Eigen report a heap allocation through
// eigen_assert while the check is armed, but NDEBUG (Release) compiles
// eigen_assert away; here it counts failed assertions instead. Redefining
// eigen_assert changes Eigen's inline functions, so every translation unit of
// the executable must include this header first (no ODR clash in the link).
#if defined(EIGEN_CORE_H) || defined(EIGEN_WORLD_VERSION)
#error "support/no_malloc.hpp must be included before any Eigen header"
#endif

#include <atomic>

namespace coopdyn_test {
/// Eigen assertions that failed (a forbidden allocation is one).
inline std::atomic<int> eigenAssertionFailures{0};
}  // namespace coopdyn_test

#define eigen_assert(x) ((x) ? (void)0 : (void)++coopdyn_test::eigenAssertionFailures)
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

namespace coopdyn_test {

/// Forbids heap allocation by Eigen for the guard's lifetime.
struct NoMalloc {
  NoMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
  NoMalloc(const NoMalloc&) = delete;
  NoMalloc& operator=(const NoMalloc&) = delete;
};

/// Control experiment for each allocation test: true when a dynamic-size
/// vector made inside the guard is seen, so the check can fail.
inline bool allocationIsCaught() {
  const int before = eigenAssertionFailures;
  {
    NoMalloc guard;
    Eigen::VectorXd v(16);
    v.setOnes();
    if (v.sum() != 16.0) return false;
  }
  const bool caught = eigenAssertionFailures > before;
  eigenAssertionFailures = before;
  return caught;
}

}  // namespace coopdyn_test
