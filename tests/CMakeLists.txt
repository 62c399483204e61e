find_package(Catch2 2.13 REQUIRED)
include(Catch)

set(COOPDYN_TEST_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# One Catch2 main, compiled once and shared by every test executable.
add_library(coopdyn_catch_main OBJECT catch_main.cpp)
target_link_libraries(coopdyn_catch_main PUBLIC Catch2::Catch2)
# Catch2's runner is not what the sanitizers check: without their
# instrumentation it compiles in 11 s instead of 29 s (GCC), and links into
# the instrumented tests as any uninstrumented library does.
if(COOPDYN_SANITIZE)
  target_compile_options(coopdyn_catch_main PRIVATE -fno-sanitize=all)
endif()

# The references that several tests share and that cost the most to compile
# (the nested autodiff of the kinetic energy, the pinned beam's and the pin and
# slot's Lagrange and Newton-Euler equations), compiled once.
add_library(coopdyn_test_support STATIC support/lagrange.cpp pinned/pinned_reference.cpp slot/slot_reference.cpp)
target_link_libraries(coopdyn_test_support PUBLIC coopdyn::coopdyn)
target_include_directories(coopdyn_test_support PUBLIC ${COOPDYN_TEST_ROOT})

# coopdyn_add_test(<name> SOURCES <files...> [SCALAR_INSTANTIATIONS <files...>]
#                  [LIBRARIES <targets...>] [LABELS <labels...>] [ALLOCATION_CHECK])
# builds one test executable and registers each of its Catch2 cases with ctest.
# SCALAR_INSTANTIATIONS are the files that explicitly instantiate every class
# template for double, float and an autodiff scalar (Sophus' practice): their
# point is that every member compiles for every scalar, which the
# instrumentation does not change, so the sanitizer build leaves them out (a
# tenth of its compile time); what they evaluate in double runs under the
# sanitizers in the other tests.
# ALLOCATION_CHECK marks an executable that checks that evaluations never touch
# the heap (support/no_malloc.hpp, test_plan_allocation.cpp). It is not built
# with the sanitizers: what an evaluation allocates is fixed by its types, the
# same in both builds; the evaluations it arms the check around run under the
# sanitizers in the other tests; and these executables, which instantiate every
# tool for every model in double and float, are among the costliest to compile.
function(coopdyn_add_test name)
  cmake_parse_arguments(ARG "ALLOCATION_CHECK" "" "SOURCES;SCALAR_INSTANTIATIONS;LIBRARIES;LABELS" ${ARGN})
  if(ARG_ALLOCATION_CHECK AND COOPDYN_SANITIZE)
    return()
  endif()
  if(NOT COOPDYN_SANITIZE)
    list(APPEND ARG_SOURCES ${ARG_SCALAR_INSTANTIATIONS})
  endif()
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:coopdyn_catch_main>)
  target_link_libraries(${name} PRIVATE coopdyn::coopdyn Catch2::Catch2 coopdyn_test_support ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE ${COOPDYN_TEST_ROOT})
  if(ARG_LABELS)
    # catch_discover_tests hands PROPERTIES to its discovery script through
    # -D and an unquoted list expansion, so a list value (two labels) must
    # reach it with each ';' escaped twice (as \\;), or the second label is
    # read as a property name. `ctest -L <label> -N` lists each label's tests.
    string(REPLACE ";" "\\\\\\\\;" labels "${ARG_LABELS}")
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 900 LABELS "${labels}")
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 900)
  endif()
endfunction()

# Each area keeps its own list of tests.
foreach(area core task plan cli integrator control pinned slot models pinocchio packaging casadi docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
