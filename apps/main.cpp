// coopdyn: the command line. Each subcommand lives in its own file
// (apps/<name>_command.cpp) and registers itself (commands.hpp).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "cli_options.hpp"
#include "commands.hpp"

namespace coopdyn::cli {

namespace {
// A function-local static, so registration from other translation units'
// initializers never sees it unconstructed.
std::vector<std::pair<std::string, CommandFactory>>& registry() {
  static std::vector<std::pair<std::string, CommandFactory>> commands;
  return commands;
}
}  // namespace

bool registerCommand(const char* name, CommandFactory factory) {
  registry().emplace_back(name, factory);
  return true;
}

void addRegisteredCommands(CLI::App& app) {
  std::vector<std::pair<std::string, CommandFactory>> commands = registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& command : commands) command.second(app);
}

}  // namespace coopdyn::cli

int main(int argc, char** argv) {
  CLI::App app{"coopdyn: dynamics of two wheeled robots carrying a beam (Burghardt, Gierlak, Skwarek)"};
  app.require_subcommand(1);
  coopdyn::cli::addRegisteredCommands(app);
  return coopdyn::cli::runApp(app, argc, argv);
}
