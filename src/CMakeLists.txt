# The compiled part of coopdyn: the SUNDIALS CVODE forward-dynamics integrator,
# coopdyn::integrator (the same name inside the build and after install).
add_library(coopdyn_integrator forward_simulation.cpp)
add_library(coopdyn::integrator ALIAS coopdyn_integrator)
# One source: nothing to merge, and GCC reads a .cpp included by a unity file
# as a header, where the Impl's members of unnamed-namespace types warn
# (-Wsubobject-linkage).
set_target_properties(coopdyn_integrator PROPERTIES EXPORT_NAME integrator POSITION_INDEPENDENT_CODE ON
                                                    UNITY_BUILD OFF)
target_link_libraries(coopdyn_integrator PUBLIC coopdyn::coopdyn PRIVATE SUNDIALS::cvode)
target_compile_features(coopdyn_integrator PUBLIC cxx_std_17)

# For a static library the private SUNDIALS::cvode still appears in the export
# (as $<LINK_ONLY:...>); coopdynConfig.cmake finds it with find_dependency when
# the component integrator is asked for.
install(TARGETS coopdyn_integrator EXPORT coopdynIntegratorTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
