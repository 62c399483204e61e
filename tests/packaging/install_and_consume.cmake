# One step of the packaging test, named by STEP. STEP=install installs the
# build tree BUILD_DIR into WORK_DIR/prefix. The other steps configure, build
# and run the project CONSUMER_SOURCE against that prefix, each in its own
# directory, so that ctest runs them side by side: STEP=header_only with
# find_package(coopdyn) and SUNDIALS and CasADi made unfindable,
# STEP=integrator with find_package(coopdyn COMPONENTS integrator), and
# STEP=casadi with coopdyn::casadi from find_package(coopdyn) alone (CasADi
# found where the build found it).
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()
function(consume)
  set(dir ${WORK_DIR}/${STEP})
  file(REMOVE_RECURSE ${dir})
  run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${dir} -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release ${ARGN})
  run(${CMAKE_COMMAND} --build ${dir})
  run(${dir}/consumer)
  if(EXISTS ${dir}/casadi_consumer)
    run(${dir}/casadi_consumer)
  endif()
endfunction()
if(STEP STREQUAL "install")
  file(REMOVE_RECURSE ${WORK_DIR})
  run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
elseif(STEP STREQUAL "header_only")
  consume(-DCONSUMER_WITH_INTEGRATOR=OFF -DCMAKE_DISABLE_FIND_PACKAGE_SUNDIALS=ON
          -DCMAKE_DISABLE_FIND_PACKAGE_casadi=ON)
elseif(STEP STREQUAL "integrator")
  consume(-DCONSUMER_WITH_INTEGRATOR=ON)
elseif(STEP STREQUAL "casadi")
  consume(-DCONSUMER_WITH_INTEGRATOR=OFF -DCONSUMER_WITH_CASADI=ON)
  if(NOT EXISTS ${WORK_DIR}/casadi/casadi_consumer)
    message(FATAL_ERROR "the casadi consumer was not built")
  endif()
else()
  message(FATAL_ERROR "unknown STEP '${STEP}'")
endif()
