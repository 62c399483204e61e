coopdyn_add_test(test_core SOURCES
  test_parameters.cpp)
