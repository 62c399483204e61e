# Google Benchmark microbenchmarks (bench/PERFORMANCE.md). bench/run.sh builds
# them in Release, runs them with repetitions and prints the table.
find_package(benchmark 1.7 CONFIG QUIET)
if(NOT benchmark_FOUND)
  message(WARNING "coopdyn: Google Benchmark not found (Debian: libbenchmark-dev); benchmarks skipped")
  return()
endif()

if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING "coopdyn: the benchmarks are built as '${CMAKE_BUILD_TYPE}', not Release: "
                  "their timings say nothing about coopdyn (bench/run.sh builds Release)")
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/pinocchio/CoopdynPinocchio.cmake)
coopdyn_find_pinocchio()

add_executable(coopdyn_bench bench_main.cpp)
# Its sources wait for the generated C (below), so they compile last: in three
# units rather than one, on both cores, the build ends sooner.
set_target_properties(coopdyn_bench PROPERTIES UNITY_BUILD_BATCH_SIZE 3)
target_link_libraries(coopdyn_bench PRIVATE coopdyn::coopdyn benchmark::benchmark)
# The generic products (D^T M D), the baseline of the closed forms, are test code.
target_include_directories(coopdyn_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _coopdyn_bt)
target_compile_definitions(coopdyn_bench PRIVATE
  COOPDYN_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  COOPDYN_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  COOPDYN_BENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_coopdyn_bt}}")

if(COOPDYN_HAVE_PINOCCHIO)
  target_sources(coopdyn_bench PRIVATE bench_pinocchio.cpp)
  target_link_libraries(coopdyn_bench PRIVATE coopdyn_pinocchio_peer)
  target_compile_definitions(coopdyn_bench PRIVATE COOPDYN_BENCH_HAVE_PINOCCHIO
                                                   COOPDYN_BENCH_PINOCCHIO_VERSION="${pinocchio_VERSION}")
endif()

# The controller designer's evaluations (regressor, controllers,
# linearisation), the pinned beam, every registered model through its class
# and the path planner: header-only, always built.
target_sources(coopdyn_bench PRIVATE bench_control.cpp bench_pinned.cpp bench_models.cpp
                                     bench_linearization.cpp bench_plan.cpp)

# f, A and B by CasADi's generated C of every model beside linearizeDynamics()
# (bench_linearization.cpp), where CasADi is found: written at build time with the
# slot's spring and damper of bench_models.cpp's parameters (1e3 N/m, 50 N s/m),
# compiled with -O3 as the rest of the Release build.
if(COOPDYN_HAVE_CASADI)
  coopdyn_casadi_generated_c(_coopdyn_bench_generated OPTIMIZATION -O3 ARGS 1000 50)
  target_sources(coopdyn_bench PRIVATE ${_coopdyn_bench_generated})
  target_compile_definitions(coopdyn_bench PRIVATE COOPDYN_BENCH_HAVE_CASADI)
endif()

# Whole-task figures need the CVODE integrator, which is optional.
if(TARGET coopdyn::integrator)
  target_sources(coopdyn_bench PRIVATE bench_task.cpp)
  target_link_libraries(coopdyn_bench PRIVATE coopdyn::integrator)
  target_compile_definitions(coopdyn_bench PRIVATE COOPDYN_BENCH_HAVE_TASK)
endif()

# CI builds the benchmarks and runs each once, briefly, so they cannot rot
# (libbenchmark 1.7 takes --benchmark_min_time in seconds, without a unit).
if(COOPDYN_BUILD_TESTS)
  add_test(NAME coopdyn_bench_smoke COMMAND coopdyn_bench --benchmark_min_time=0.001)
  set_tests_properties(coopdyn_bench_smoke PROPERTIES LABELS "no_sanitize;bench" TIMEOUT 600)
endif()
