#pragma once
/// @file commands.hpp
/// @brief The registry of `coopdyn` subcommands. Each subcommand lives in its
/// own source file apps/<name>_command.cpp (picked up by apps/CMakeLists.txt)
/// and registers itself, so adding one touches no shared file:
///
///     namespace coopdyn::cli {
///     void addSimulateCommand(CLI::App& app) { CLI::App* sub = app.add_subcommand("simulate", "..."); ... }
///     namespace { const bool kRegistered = registerCommand("simulate", &addSimulateCommand); }
///     }

#include <CLI/CLI.hpp>

namespace coopdyn::cli {

/// Adds one subcommand to the main app.
using CommandFactory = void (*)(CLI::App& app);

/// Registers a subcommand factory under its name (called from a namespace-
/// scope initializer of the command's source file); returns true.
bool registerCommand(const char* name, CommandFactory factory);

/// Calls every registered factory on `app`, in alphabetical order of name.
void addRegisteredCommands(CLI::App& app);

}  // namespace coopdyn::cli
