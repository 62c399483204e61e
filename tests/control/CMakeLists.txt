coopdyn_add_test(test_control SOURCES
  test_regressor.cpp
  test_controllers.cpp
  test_linearization.cpp)

# Its own executable: it redefines eigen_assert (see the file).
coopdyn_add_test(test_control_allocation SOURCES
  test_control_allocation.cpp)

# Closed loop against the CVODE simulation (the compiled part).
coopdyn_add_test(test_closed_loop SOURCES
  test_closed_loop.cpp
  LIBRARIES coopdyn::integrator)
