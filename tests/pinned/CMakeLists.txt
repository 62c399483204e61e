coopdyn_add_test(test_pinned SOURCES
  test_pinned_derivations.cpp
  test_pinned_kinematics.cpp
  test_pinned_forces.cpp
  test_pinned_forward.cpp
  test_pinned_tasks.cpp
  test_pinned_model.cpp
  SCALAR_INSTANTIATIONS test_pinned_instantiation.cpp test_pinned_model_instantiation.cpp)

# Its own executable: it redefines eigen_assert (support/no_malloc.hpp).
coopdyn_add_test(test_pinned_allocation SOURCES test_pinned_no_malloc.cpp test_pinned_model_no_malloc.cpp
                 ALLOCATION_CHECK)
