coopdyn_add_test(test_integrator SOURCES
  test_integrator.cpp
  test_round_trip.cpp
  LIBRARIES coopdyn::integrator
  LABELS integrator)
