cmake_minimum_required(VERSION 3.25)
project(coopdyn VERSION 0.1.0 DESCRIPTION "Closed-form dynamics of two wheeled robots carrying a beam"
        LANGUAGES CXX)

set(COOPDYN_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(COOPDYN_BUILD_TESTS "Build the Catch2 test suite" ${COOPDYN_TOP_LEVEL})
option(COOPDYN_BUILD_BENCHMARKS "Build the Google Benchmark suite" ${COOPDYN_TOP_LEVEL})
option(COOPDYN_BUILD_APPS "Build the coopdyn command line (needs the integrator)" ${COOPDYN_TOP_LEVEL})
option(COOPDYN_BUILD_INTEGRATOR "Build the compiled SUNDIALS CVODE integrator if SUNDIALS is found" ON)
option(COOPDYN_BUILD_PYTHON "Build the Python extension coopdyn._core (pip install . sets it)" OFF)
option(COOPDYN_WERROR "Treat warnings as errors" OFF)
option(COOPDYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(COOPDYN_TOP_LEVEL)
  add_compile_options(-Wall -Wextra -Wpedantic)
  if(COOPDYN_WERROR)
    add_compile_options(-Werror)
  endif()
  if(COOPDYN_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    # -Og -g1 after the build type's flags (the last -O and -g win), and for
    # GCC -fno-tree-pta (with the GNU-only flags below): with the sanitizers' instrumentation GCC's points-to
    # analysis takes half the compile time of the autodiff-heavy tests
    # (test_paper_model.cpp: 170 s at -O1, 90 s at -O1 -fno-tree-pta, 42 s at
    # -Og -fno-tree-pta, measured with -ftime-report), and the whole
    # sanitizer build takes about half as long, while the tests run as fast
    # as at -O1 (48 s). The sanitizers look for memory errors and undefined
    # behaviour, which the optimisation level does not hide.
    add_compile_options(-Og -g1)
    # And fewer random samples per property (tests/support/random_model.hpp):
    # the Release phase runs every property at full size.
    add_compile_definitions(COOPDYN_TEST_SAMPLES=100)
    # And the templated tests in double only (tests/support/test_scalars.hpp).
    add_compile_definitions(COOPDYN_TEST_DOUBLE_ONLY)
    # GCC only: -fno-tree-pta (above), and GCC 12 reports false -Wmaybe-uninitialized inside libstdc++ (std::function in
    # std::regex, used by Catch2) once the sanitizers instrument the code; GCC's own
    # documentation warns of such false positives under -fsanitize.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      add_compile_options(-fno-tree-pta -Wno-maybe-uninitialized)
    endif()
    add_link_options(-fsanitize=address,undefined)
  endif()
endif()

# One translation unit per target (CMake's unity build, batches of up to 8
# sources): the tests of one executable instantiate the same model templates,
# which is most of their compile time (template instantiation is 86 % of a test
# file's under GCC), and in one unit they are instantiated once: test_pinned's
# six sources and two instantiation files compile in 43 s instead of 128 s
# (Clang, Release). Sources keep their helpers in unnamed namespaces under
# distinct names, and share them through tests/support/.
option(COOPDYN_UNITY_BUILD "Compile each target's sources as one translation unit" ${COOPDYN_TOP_LEVEL})
if(COOPDYN_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Optional: CasADi for the symbolic models and `coopdyn export` (sets COOPDYN_HAVE_CASADI).
include(cmake/CoopdynCasadi.cmake)

# Header-only core: coopdyn::coopdyn, the same name inside the build and after install.
add_library(coopdyn INTERFACE)
add_library(coopdyn::coopdyn ALIAS coopdyn)
target_include_directories(coopdyn INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(coopdyn INTERFACE Eigen3::Eigen)
target_compile_features(coopdyn INTERFACE cxx_std_17)

# coopdyn with CasADi's SX as a scalar (coopdyn/casadi.hpp), only where CasADi is found;
# coopdyn::casadi inside the build and after install.
if(COOPDYN_HAVE_CASADI)
  add_library(coopdyn_casadi INTERFACE)
  add_library(coopdyn::casadi ALIAS coopdyn_casadi)
  set_target_properties(coopdyn_casadi PROPERTIES EXPORT_NAME casadi)
  target_link_libraries(coopdyn_casadi INTERFACE coopdyn casadi::casadi)
endif()

# Compiled part: the SUNDIALS CVODE forward-dynamics integrator, built only
# when SUNDIALS is found; the header-only floor needs Eigen alone. What runs
# the integrator (the command line, its tests) is off without it.
set(COOPDYN_HAVE_INTEGRATOR OFF)
if(COOPDYN_BUILD_INTEGRATOR)
  find_package(SUNDIALS 6 COMPONENTS cvode)
  if(SUNDIALS_FOUND)
    set(COOPDYN_HAVE_INTEGRATOR ON)
    add_subdirectory(src)
  else()
    message(STATUS "coopdyn: SUNDIALS (CVODE) not found: the integrator, the command line and their tests are off")
  endif()
endif()

if(COOPDYN_BUILD_APPS AND COOPDYN_HAVE_INTEGRATOR)
  add_subdirectory(apps)
endif()

if(COOPDYN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(COOPDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(COOPDYN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The API reference: the `docs` target, where Doxygen is found.
include(cmake/CoopdynDocs.cmake)

# Installation and the exported package.
install(DIRECTORY include/coopdyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS coopdyn EXPORT coopdynTargets)
install(EXPORT coopdynTargets NAMESPACE coopdyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/coopdyn)
if(COOPDYN_HAVE_INTEGRATOR)
  # Its own export file, loaded only for find_package(coopdyn COMPONENTS integrator).
  install(EXPORT coopdynIntegratorTargets NAMESPACE coopdyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/coopdyn)
endif()
if(COOPDYN_HAVE_CASADI)
  # Its own export file too, loaded where coopdynConfig.cmake finds CasADi (the
  # headers are those installed above; libcasadi is CasADi's own).
  install(TARGETS coopdyn_casadi EXPORT coopdynCasadiTargets)
  install(EXPORT coopdynCasadiTargets NAMESPACE coopdyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/coopdyn)
  set(COOPDYN_CASADI_DIR_HINT "${casadi_DIR}")
endif()
configure_package_config_file(cmake/coopdynConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/coopdynConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/coopdyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/coopdynConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/coopdynConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/coopdynConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/coopdyn)
