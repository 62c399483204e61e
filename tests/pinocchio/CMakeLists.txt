# coopdyn against Pinocchio (bench/pinocchio/): built and run only where
# Pinocchio is found; scripts/install-deps.sh installs it for CI.
include(${PROJECT_SOURCE_DIR}/bench/pinocchio/CoopdynPinocchio.cmake)
coopdyn_find_pinocchio()
if(COOPDYN_HAVE_PINOCCHIO)
  coopdyn_add_test(test_pinocchio SOURCES test_pinocchio.cpp
                   LIBRARIES coopdyn_pinocchio_peer
                   LABELS pinocchio)
endif()
