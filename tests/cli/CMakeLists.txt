# End-to-end tests of the coopdyn command line (needs the apps).
if(TARGET coopdyn_app)
  coopdyn_add_test(test_cli SOURCES test_cli.cpp LABELS cli)
  target_compile_definitions(test_cli PRIVATE COOPDYN_EXE="$<TARGET_FILE:coopdyn_app>"
                                              COOPDYN_CLI_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/work")
  add_dependencies(test_cli coopdyn_app)
endif()
