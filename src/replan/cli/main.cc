// `replan`: one executable, one subcommand per job.
#include <spdlog/spdlog.h>

#include <exception>
#include <iostream>
#include <map>

#include "replan/cli/commands.h"
#include "replan/common/error.h"
#include "replan/common/strings.h"
#include "replan/sim/mujoco_errors.h"

namespace replan::cli {

static std::vector<CommandFactory>& Registry() {
  static std::vector<CommandFactory> registry;
  return registry;
}

bool RegisterCommand(CommandFactory factory) {
  Registry().push_back(std::move(factory));
  return true;
}

const std::vector<CommandFactory>& Commands() { return Registry(); }

}  // namespace replan::cli

int main(int argc, char** argv) {
  // Before anything calls MuJoCo: its errors throw instead of waiting on stdin.
  replan::InstallMujocoErrorHandlers();
  CLI::App app{"replan: robotic replanning with perception and language models"};
  app.require_subcommand(1);
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error")->capture_default_str();
  std::map<CLI::App*, replan::cli::CommandRunner> runners;
  for (const auto& factory : replan::cli::Commands()) {
    size_t before = app.get_subcommands({}).size();
    auto runner = factory(app);
    auto subs = app.get_subcommands({});
    if (subs.size() > before) runners[subs.back()] = std::move(runner);
  }
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));
  try {
    for (auto* sub : app.get_subcommands()) {
      auto it = runners.find(sub);
      if (it != runners.end()) return it->second();
    }
  } catch (const replan::InputError& e) {
    std::cerr << "error: " << replan::ValidUtf8(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << replan::ValidUtf8(e.what()) << "\n";
    return 1;
  }
  return 0;
}
