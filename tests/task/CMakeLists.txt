coopdyn_add_test(test_task SOURCES
  test_task_kinematics.cpp
  test_task_dynamics.cpp
  test_path_heading.cpp
  LABELS task)

# Its own executable: support/no_malloc.hpp redefines eigen_assert.
coopdyn_add_test(test_task_allocation SOURCES test_task_allocation.cpp LABELS task ALLOCATION_CHECK)

# Paths through waypoints, the formation along them, timed trajectories.
coopdyn_add_test(test_path SOURCES test_spline_path.cpp test_path_motion.cpp LABELS task path)
# Its own executable: support/no_malloc.hpp redefines eigen_assert.
coopdyn_add_test(test_path_allocation SOURCES test_path_allocation.cpp LABELS task path ALLOCATION_CHECK)
