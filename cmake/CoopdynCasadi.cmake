# Finds CasADi (its C++ headers, libcasadi and casadi-config.cmake, as the
# PyPI wheel `casadi` ships them under site-packages/casadi) and sets
# COOPDYN_HAVE_CASADI. COOPDYN_WITH_CASADI: AUTO (default) uses CasADi when
# it is found and skips what needs it otherwise; ON requires it; OFF never
# looks. COOPDYN_CASADI_PREFIX may name a venv (scripts/install-deps.sh makes
# build/pyvenv), a site-packages/casadi directory or a CasADi install prefix;
# a CasADi found through CMAKE_PREFIX_PATH works as well.

set(COOPDYN_WITH_CASADI AUTO CACHE STRING "Use CasADi (symbolic models, coopdyn export): AUTO, ON or OFF")
set_property(CACHE COOPDYN_WITH_CASADI PROPERTY STRINGS AUTO ON OFF)
if(DEFINED ENV{COOPDYN_CASADI_PREFIX})
  set(_coopdyn_casadi_default "$ENV{COOPDYN_CASADI_PREFIX}")
elseif(COOPDYN_BUILD_PYTHON)
  # The Python package (pip install .): the casadi package of the Python that
  # builds it, which with --no-build-isolation is the one it runs with, so that
  # coopdyn._casadi_functions and casadi share one libcasadi; none (no
  # CasADi) when that Python has no casadi, as in an isolated build.
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter)
  execute_process(COMMAND "${Python_EXECUTABLE}" -c "import casadi, os; print(os.path.dirname(casadi.__file__))"
                  OUTPUT_VARIABLE _coopdyn_casadi_default OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _coopdyn_casadi_python ERROR_QUIET)
  if(NOT _coopdyn_casadi_python EQUAL 0)
    set(_coopdyn_casadi_default "${CMAKE_CURRENT_BINARY_DIR}/no-casadi-in-python")
  endif()
else()
  set(_coopdyn_casadi_default "${PROJECT_SOURCE_DIR}/build/pyvenv")
endif()
set(COOPDYN_CASADI_PREFIX "${_coopdyn_casadi_default}"
    CACHE PATH "Where CasADi is installed: a venv, a site-packages/casadi directory or a prefix")

set(COOPDYN_HAVE_CASADI OFF)
if(NOT COOPDYN_WITH_CASADI STREQUAL "OFF")
  file(GLOB _coopdyn_casadi_hints LIST_DIRECTORIES true
       "${COOPDYN_CASADI_PREFIX}/cmake"
       "${COOPDYN_CASADI_PREFIX}/lib/python3*/site-packages/casadi/cmake"
       "${COOPDYN_CASADI_PREFIX}/lib64/python3*/site-packages/casadi/cmake")
  if(COOPDYN_WITH_CASADI STREQUAL "ON")
    find_package(casadi 3.6 CONFIG REQUIRED HINTS ${_coopdyn_casadi_hints} ${COOPDYN_CASADI_PREFIX})
  else()
    find_package(casadi 3.6 CONFIG QUIET HINTS ${_coopdyn_casadi_hints} ${COOPDYN_CASADI_PREFIX})
  endif()
  if(casadi_FOUND AND TARGET casadi::casadi)
    set(COOPDYN_HAVE_CASADI ON)
    message(STATUS "coopdyn: CasADi ${casadi_VERSION} found (${casadi_DIR}): symbolic models, coopdyn export")
  endif()
endif()
if(NOT COOPDYN_HAVE_CASADI)
  message(STATUS "coopdyn: CasADi not used (COOPDYN_WITH_CASADI=${COOPDYN_WITH_CASADI}, "
                 "COOPDYN_CASADI_PREFIX=${COOPDYN_CASADI_PREFIX}): its tests and `coopdyn export` are off")
endif()

# The generated C of the models is C (enable_language must be called at file scope).
if(COOPDYN_HAVE_CASADI)
  enable_language(C)
endif()

# coopdyn_casadi_generated_c(<variable> [OPTIMIZATION <flag>] [ARGS <generate_c arguments>...]):
# the generated C of every registered model's functions (tests/casadi/generate_c.cpp,
# <model>.c in this directory's build tree, and c_math.c, their sin, cos and tanh
# alone), written at build time and listed in
# <variable> for a target of this directory to compile (a custom command's output
# is visible in the directory that defines it only). OPTIMIZATION is the flag they
# are compiled with (default -O2); ARGS are passed on to generate_c after the
# directory. CasADi's generated code has warnings of its own, which are not
# coopdyn's to fix: they are off for these files.
function(coopdyn_casadi_generated_c variable)
  cmake_parse_arguments(PARSE_ARGV 1 _gen "" "OPTIMIZATION" "ARGS")
  if(NOT _gen_OPTIMIZATION)
    set(_gen_OPTIMIZATION -O2)
  endif()
  if(NOT TARGET coopdyn_generate_c)
    add_executable(coopdyn_generate_c ${PROJECT_SOURCE_DIR}/tests/casadi/generate_c.cpp)
    target_link_libraries(coopdyn_generate_c PRIVATE coopdyn::casadi)
  endif()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(files "")
  foreach(model paper pinned slot)
    list(APPEND files ${dir}/${model}.c)
  endforeach()
  list(APPEND files ${dir}/c_math.c)
  add_custom_command(OUTPUT ${files}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
                     COMMAND coopdyn_generate_c ${dir} ${_gen_ARGS}
                     DEPENDS coopdyn_generate_c
                     COMMENT "Generating the models' C with CasADi (${dir})")
  set_source_files_properties(${files} PROPERTIES COMPILE_OPTIONS "-w;${_gen_OPTIMIZATION}")
  set(${variable} ${files} PARENT_SCOPE)
endfunction()
