# Finds Pinocchio where it is installed and defines the static library
# coopdyn_pinocchio_peer (bench/pinocchio/pinocchio_peer.cpp), the coopdyn
# model as a Pinocchio tree. Included by bench/ and tests/pinocchio/.
#
# The pip package `pin` ships Pinocchio's C++ headers, libraries and CMake
# configs, with its Boost, coal and urdfdom, under <site-packages>/cmeel.prefix.
# COOPDYN_PINOCCHIO_PREFIX may name a cmeel.prefix, a venv (scripts/install-deps.sh
# makes build/pyvenv) or a `pip install --target` directory; a Pinocchio found
# through CMAKE_PREFIX_PATH works as well.
#
# Sets COOPDYN_HAVE_PINOCCHIO. Only the header-only target
# pinocchio::pinocchio_headers is used, so every Pinocchio algorithm is
# compiled in pinocchio_peer.cpp against the same Eigen as coopdyn (Debian's
# 3.4): no second Eigen, and no precompiled instantiation built against
# another one, meets coopdyn's in a program.

set(COOPDYN_PINOCCHIO_PEER_DIR "${CMAKE_CURRENT_LIST_DIR}")
# The default follows scripts/install-deps.sh: $ENV{COOPDYN_PINOCCHIO_PREFIX}
# if set, else build/pyvenv in the source tree.
if(DEFINED ENV{COOPDYN_PINOCCHIO_PREFIX})
  set(_coopdyn_pin_default "$ENV{COOPDYN_PINOCCHIO_PREFIX}")
else()
  set(_coopdyn_pin_default "${PROJECT_SOURCE_DIR}/build/pyvenv")
endif()
set(COOPDYN_PINOCCHIO_PREFIX "${_coopdyn_pin_default}"
    CACHE PATH "Where Pinocchio is installed: a cmeel.prefix, a venv or a pip --target directory")

macro(coopdyn_find_pinocchio)
  set(_coopdyn_pin_hints "")
  set(_coopdyn_pin_root "${COOPDYN_PINOCCHIO_PREFIX}")
  if(EXISTS "${_coopdyn_pin_root}/lib/cmake/pinocchio")
    list(APPEND _coopdyn_pin_hints "${_coopdyn_pin_root}")
  endif()
  file(GLOB _coopdyn_pin_cmeel LIST_DIRECTORIES true
       "${_coopdyn_pin_root}/cmeel.prefix"
       "${_coopdyn_pin_root}/lib/python3*/site-packages/cmeel.prefix"
       "${_coopdyn_pin_root}/lib64/python3*/site-packages/cmeel.prefix")
  list(APPEND _coopdyn_pin_hints ${_coopdyn_pin_cmeel})
  # Pinocchio's config finds Boost, coal and urdfdom with find_dependency,
  # which looks in CMAKE_PREFIX_PATH (directory scope: bench/ or tests/pinocchio/).
  list(APPEND CMAKE_PREFIX_PATH ${_coopdyn_pin_hints})
  # CMake 3.25's FindBoost does not know cmeel's Boost 1.90 and would warn
  # once per component; the components Pinocchio asks for are found all the same.
  set(Boost_NO_WARN_NEW_VERSIONS ON)
  find_package(pinocchio CONFIG QUIET HINTS ${_coopdyn_pin_hints})
  if(pinocchio_FOUND AND TARGET pinocchio::pinocchio_headers)
    set(COOPDYN_HAVE_PINOCCHIO TRUE)
    if(NOT TARGET coopdyn_pinocchio_peer)
      message(STATUS "coopdyn: Pinocchio ${pinocchio_VERSION} found in ${pinocchio_DIR}")
      add_library(coopdyn_pinocchio_peer STATIC ${COOPDYN_PINOCCHIO_PEER_DIR}/pinocchio_peer.cpp)
      target_include_directories(coopdyn_pinocchio_peer PUBLIC ${COOPDYN_PINOCCHIO_PEER_DIR})
      # Imported targets' include directories are SYSTEM includes, so
      # Pinocchio's and Boost's own warnings do not fail -Werror.
      target_link_libraries(coopdyn_pinocchio_peer PRIVATE pinocchio::pinocchio_headers Eigen3::Eigen)
      target_compile_features(coopdyn_pinocchio_peer PUBLIC cxx_std_17)
    endif()
  else()
    set(COOPDYN_HAVE_PINOCCHIO FALSE)
    message(STATUS "coopdyn: Pinocchio not found (COOPDYN_PINOCCHIO_PREFIX=${COOPDYN_PINOCCHIO_PREFIX}); "
                   "its benchmarks and tests are skipped. scripts/install-deps.sh installs it.")
  endif()
endmacro()
