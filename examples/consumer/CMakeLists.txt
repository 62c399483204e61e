# A small outside project that uses an installed coopdyn through find_package.
# CONSUMER_WITH_INTEGRATOR=OFF: the header-only floor alone, which must not
# need SUNDIALS (the packaging test configures it with
# -DCMAKE_DISABLE_FIND_PACKAGE_SUNDIALS=ON).
cmake_minimum_required(VERSION 3.25)
project(coopdyn_consumer LANGUAGES CXX)
option(CONSUMER_WITH_INTEGRATOR "Use find_package(coopdyn COMPONENTS integrator)" ON)
if(CONSUMER_WITH_INTEGRATOR)
  find_package(coopdyn 0.1 REQUIRED COMPONENTS integrator)
else()
  find_package(coopdyn 0.1 REQUIRED)
  if(TARGET coopdyn::integrator)
    message(FATAL_ERROR "find_package(coopdyn) without components loaded coopdyn::integrator")
  endif()
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE coopdyn::coopdyn)
if(CONSUMER_WITH_INTEGRATOR)
  target_link_libraries(consumer PRIVATE coopdyn::integrator)
  target_compile_definitions(consumer PRIVATE COOPDYN_CONSUMER_HAS_INTEGRATOR=1)
endif()
