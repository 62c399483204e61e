coopdyn_add_test(test_control SOURCES
  test_regressor.cpp
  test_controllers.cpp)
