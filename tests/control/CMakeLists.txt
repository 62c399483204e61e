coopdyn_add_test(test_control SOURCES
  test_regressor.cpp
  test_controllers.cpp
  test_linearization.cpp)

# Its own executable: it redefines eigen_assert (see the file).
coopdyn_add_test(test_control_allocation SOURCES
  test_control_allocation.cpp)
