coopdyn_add_test(test_core SOURCES
  test_parameters.cpp
  test_kinematics.cpp
  test_dynamics.cpp
  test_projected.cpp
  test_energy.cpp
  test_paper_model.cpp
  test_sin_cos.cpp
  SCALAR_INSTANTIATIONS test_instantiation.cpp)

# Its own executable: it redefines eigen_assert (see the file).
coopdyn_add_test(test_allocation SOURCES test_allocation.cpp ALLOCATION_CHECK)
