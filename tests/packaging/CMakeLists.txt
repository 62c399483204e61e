# 1. The README's quickstart, extracted from README.md at configure time, is
#    compiled and run, so the snippet cannot rot.
set(readme ${PROJECT_SOURCE_DIR}/README.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${readme})
file(READ ${readme} readme_text)
string(REGEX MATCH "<!-- quickstart -->\n```cpp\n(.*)```\n<!-- /quickstart -->" found "${readme_text}")
if(NOT found)
  message(FATAL_ERROR "README.md has no <!-- quickstart --> C++ block")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_quickstart.cpp "${CMAKE_MATCH_1}")
add_executable(readme_quickstart ${CMAKE_CURRENT_BINARY_DIR}/readme_quickstart.cpp)
target_link_libraries(readme_quickstart PRIVATE coopdyn::coopdyn)
add_test(NAME "readme: quickstart compiles and runs" COMMAND readme_quickstart)

# 2. Install into a temporary prefix and build an outside project against it:
#    header-only with find_package(coopdyn) and SUNDIALS and CasADi unfindable,
#    with find_package(coopdyn COMPONENTS integrator), and, where CasADi is
#    found, with coopdyn::casadi. The install is a fixture of the three
#    consumers, which ctest runs side by side. Not in the sanitizer build: the
#    installed files and their CMake configuration do not depend on the
#    instrumentation, and the Release build installs and consumes them.
if(NOT COOPDYN_SANITIZE)
  function(coopdyn_packaging_test name step)
    add_test(NAME "${name}"
             COMMAND ${CMAKE_COMMAND}
                     -DSTEP=${step}
                     -DBUILD_DIR=${PROJECT_BINARY_DIR}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                     -DCONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/examples/consumer
                     -DGENERATOR=${CMAKE_GENERATOR}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
    # COST: ctest -j starts the costliest tests first, and these, which configure
    # and compile an outside project (up to 40 s for the CasADi one), would
    # otherwise start last and run on one core at the end.
    set_tests_properties("${name}" PROPERTIES COST 100)
  endfunction()
  coopdyn_packaging_test("packaging: install into a temporary prefix" install)
  set_tests_properties("packaging: install into a temporary prefix"
                       PROPERTIES TIMEOUT 300 FIXTURES_SETUP coopdyn_installed)
  set(consumer_steps header_only)
  if(COOPDYN_HAVE_INTEGRATOR)
    list(APPEND consumer_steps integrator)
  endif()
  if(COOPDYN_HAVE_CASADI)
    list(APPEND consumer_steps casadi)
  endif()
  foreach(step ${consumer_steps})
    set(name "packaging: an outside project builds with find_package(coopdyn) (${step})")
    coopdyn_packaging_test("${name}" ${step})
    set_tests_properties("${name}" PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED coopdyn_installed)
  endforeach()
endif()

# 3. The examples a controller author starts from, built in the tree and run:
#    the 1 kHz control loop written once over the model (every registered
#    model), and a consumer compiled with -fno-exceptions (Release build only:
#    its point is that coopdyn compiles without exceptions, which the
#    instrumentation does not change). Their own CMakeLists.txt build them
#    against an installed coopdyn.
add_executable(example_control_loop ${PROJECT_SOURCE_DIR}/examples/control_loop/main.cpp)
target_link_libraries(example_control_loop PRIVATE coopdyn::coopdyn)
add_test(NAME "examples: the 1 kHz control loop tracks on every registered model" COMMAND example_control_loop)
set_tests_properties("examples: the 1 kHz control loop tracks on every registered model" PROPERTIES COST 10)
if(NOT COOPDYN_SANITIZE)
  add_executable(example_no_exceptions ${PROJECT_SOURCE_DIR}/examples/no_exceptions/main.cpp)
  target_link_libraries(example_no_exceptions PRIVATE coopdyn::coopdyn)
  target_compile_options(example_no_exceptions PRIVATE -fno-exceptions)
  add_test(NAME "examples: models and a controller compile and run with -fno-exceptions" COMMAND example_no_exceptions)
endif()
