coopdyn_add_test(test_slot SOURCES
  test_slot_derivations.cpp
  test_slot_model.cpp
  test_slot_tasks.cpp
  SCALAR_INSTANTIATIONS test_slot_instantiation.cpp)

# Its own executable: it redefines eigen_assert (support/no_malloc.hpp).
coopdyn_add_test(test_slot_allocation SOURCES test_slot_no_malloc.cpp ALLOCATION_CHECK)
