coopdyn_add_test(test_task SOURCES
  test_task_kinematics.cpp
  test_task_dynamics.cpp
  LABELS task)
