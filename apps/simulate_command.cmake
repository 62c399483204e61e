# `coopdyn simulate` needs the compiled SUNDIALS integrator.
target_link_libraries(coopdyn_app PRIVATE coopdyn::integrator)
