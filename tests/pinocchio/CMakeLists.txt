# coopdyn against Pinocchio (bench/pinocchio/): built and run only where
# Pinocchio is found; scripts/install-deps.sh installs it for CI.
#
# Not in the sanitizer build: compiling Pinocchio's templates with
# -fsanitize=address,undefined -g takes over 25 minutes and 9 GB of memory
# for the one peer file on the 2-core machine, for a test whose own code
# is a few fixed-size products; the Release build runs it.
if(COOPDYN_SANITIZE)
  message(STATUS "coopdyn: tests/pinocchio skipped in the sanitizer build")
  return()
endif()
include(${PROJECT_SOURCE_DIR}/bench/pinocchio/CoopdynPinocchio.cmake)
coopdyn_find_pinocchio()
if(COOPDYN_HAVE_PINOCCHIO)
  coopdyn_add_test(test_pinocchio SOURCES test_pinocchio.cpp
                   LIBRARIES coopdyn_pinocchio_peer
                   LABELS pinocchio)
endif()
