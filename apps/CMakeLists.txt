# The coopdyn command line: one executable, one source file per subcommand.
# A subcommand is apps/<name>_command.cpp and registers itself (commands.hpp),
# so adding one needs no change here (re-run cmake to pick up a new file).
find_package(CLI11 2.1 REQUIRED)

file(GLOB COOPDYN_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)

# Shared, reusable code for every subcommand: options, config files, atomic CSV.
add_library(coopdyn_cli_common STATIC cli_options.cpp csv_writer.cpp)
target_include_directories(coopdyn_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coopdyn_cli_common PUBLIC coopdyn::coopdyn CLI11::CLI11)

# The commands are compiled into the executable itself (not a static library),
# so their self-registering initializers are always linked in.
add_executable(coopdyn_app main.cpp ${COOPDYN_COMMAND_SOURCES})
set_target_properties(coopdyn_app PROPERTIES OUTPUT_NAME coopdyn)
target_link_libraries(coopdyn_app PRIVATE coopdyn_cli_common coopdyn::coopdyn CLI11::CLI11)
# `cmake --build ... --target coopdyn_cli` builds the command line (scripts/run.sh).
add_custom_target(coopdyn_cli DEPENDS coopdyn_app)
# A subcommand needing more (libraries, definitions) may add apps/<name>_command.cmake,
# included here, e.g. target_link_libraries(coopdyn_app PRIVATE coopdyn::integrator).
file(GLOB COOPDYN_COMMAND_CMAKE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cmake)
foreach(extra ${COOPDYN_COMMAND_CMAKE})
  include(${extra})
endforeach()
install(TARGETS coopdyn_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS plot_figures.py DESTINATION ${CMAKE_INSTALL_DATADIR}/coopdyn)
