find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main, compiled once and shared by every test executable.
add_library(coopdyn_catch_main OBJECT catch_main.cpp)
target_link_libraries(coopdyn_catch_main PUBLIC Catch2::Catch2)

# coopdyn_add_test(<name> SOURCES <files...> [LIBRARIES <targets...>])
# builds one test executable and registers each of its Catch2 cases with ctest.
function(coopdyn_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:coopdyn_catch_main>)
  target_link_libraries(${name} PRIVATE coopdyn::coopdyn Catch2::Catch2 ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600)
endfunction()

coopdyn_add_test(test_core SOURCES
  core/test_parameters.cpp)
