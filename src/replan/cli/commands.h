// Subcommands of the `replan` executable; each lives in its own cmd_<name>.cc.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace replan::cli {

// A registered subcommand: adds itself to `app` and returns the function that runs it.
using CommandRunner = std::function<int()>;
using CommandFactory = std::function<CommandRunner(CLI::App& app)>;

// Registers a subcommand at static-initialisation time (see REPLAN_COMMAND).
bool RegisterCommand(CommandFactory factory);
const std::vector<CommandFactory>& Commands();

}  // namespace replan::cli

// Defines a subcommand: REPLAN_COMMAND(Motion) { auto* sub = app.add_subcommand(...); return run; }
#define REPLAN_COMMAND(name)                                                            \
  static ::replan::cli::CommandRunner Register##name(CLI::App& app);                    \
  [[maybe_unused]] static const bool kRegistered##name =                                \
      ::replan::cli::RegisterCommand(&Register##name);                                  \
  static ::replan::cli::CommandRunner Register##name(CLI::App& app)
