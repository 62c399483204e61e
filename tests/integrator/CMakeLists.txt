coopdyn_add_test(test_integrator SOURCES
  test_integrator.cpp
  LIBRARIES coopdyn::integrator
  LABELS integrator)
