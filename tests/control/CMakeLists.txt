coopdyn_add_test(test_control SOURCES
  test_regressor.cpp
  test_controllers.cpp
  test_linearization.cpp
  test_model_controllers.cpp)

# Its own executable: it redefines eigen_assert (see the file).
coopdyn_add_test(test_control_allocation SOURCES
  test_control_allocation.cpp
  ALLOCATION_CHECK)

# Closed loop against the CVODE simulation (the compiled part, when built).
if(TARGET coopdyn::integrator)
  coopdyn_add_test(test_closed_loop SOURCES
    test_closed_loop.cpp
    LIBRARIES coopdyn::integrator)
endif()

# `coopdyn track` end to end: the default run (adaptive Slotine-Li) at a low
# output rate, and the header of its CSV.
if(TARGET coopdyn_app)
  add_test(NAME "coopdyn track: default run meets 1e-3 rad"
           COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:coopdyn_app> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/track_default.csv
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_track_cli.cmake)
  set_tests_properties("coopdyn track: default run meets 1e-3 rad" PROPERTIES TIMEOUT 300 LABELS cli)
  # The paper-model controllers against the pinned beam (measured at 50 Hz
  # output: RMS 2.0e-3 rad, M 1.66 cm off at 20 s for adaptive Slotine-Li).
  foreach(controller computed-torque slotine-li adaptive-slotine-li)
    set(name "coopdyn track --plant pinned --controller ${controller}: RMS below 1e-2 rad, M within 3 cm")
    add_test(NAME "${name}"
             COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:coopdyn_app>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/track_pinned_${controller}.csv
                     "-DARGS=--plant pinned --controller ${controller}" -DMAX_RMS=0.01 -DMAX_FINAL=0.03
                     "-DEXPECT=plant: pinned-beam model" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_track_cli.cmake)
    set_tests_properties("${name}" PROPERTIES TIMEOUT 300 LABELS cli)
  endforeach()
  # The pinned beam's own model in the controller (measured at 50 Hz output:
  # RMS 7.0e-4 rad, M 1.68 cm off at 20 s for adaptive Slotine-Li; 2.0e-3 rad
  # with the paper's model above).
  set(name "coopdyn track --plant pinned --controller-model pinned: RMS below 1e-3 rad, M within 3 cm")
  add_test(NAME "${name}"
           COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:coopdyn_app>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/track_pinned_pinned.csv
                   "-DARGS=--plant pinned --controller-model pinned" -DMAX_RMS=0.001 -DMAX_FINAL=0.03 -DTHETA0=translation
                   "-DEXPECT=adaptive-slotine-li on the pinned-beam model, plant: pinned-beam model"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_track_cli.cmake)
  set_tests_properties("${name}" PROPERTIES TIMEOUT 300 LABELS cli)
endif()
