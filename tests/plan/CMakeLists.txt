coopdyn_add_test(test_plan SOURCES
  test_polygon_projection.cpp
  test_path_coefficients.cpp
  test_planner.cpp
  LABELS plan)

# Its own executable: it replaces the global operator new (which
# AddressSanitizer replaces too: another reason it is not built with the sanitizers).
coopdyn_add_test(test_plan_allocation SOURCES test_plan_allocation.cpp LABELS plan ALLOCATION_CHECK)
