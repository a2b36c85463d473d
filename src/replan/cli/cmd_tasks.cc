// `replan tasks`: the benchmark's tasks with their scenes and instructions.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "replan/bench/task.h"
#include "replan/cli/commands.h"
#include "replan/common/error.h"
#include "replan/common/strings.h"

namespace {

struct TasksOptions {
  std::vector<std::string> dirs;  // extra folders of task files
};

int Run(const TasksOptions& opts) {
  std::vector<std::filesystem::path> dirs = replan::TaskDirs();
  for (const auto& dir : opts.dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      throw replan::InputError(fmt::format("--dir: '{}' is not a folder", replan::Printable(dir)));
    }
    dirs.emplace_back(dir);
  }
  int broken = 0;
  fmt::print("{:<6} {:<14} {}\n", "id", "scene", "instruction");
  for (const auto& file : replan::ListTaskFiles(dirs)) {
    try {
      const replan::Task task = replan::LoadTask(file.string());
      fmt::print("{:<6} {:<14} {}\n", replan::Printable(task.id), task.scene->name(),
                 replan::Printable(task.instruction));
    } catch (const replan::InputError& e) {
      ++broken;
      fmt::print("{:<6} {:<14} error: {}\n", replan::Printable(file.stem().string()), "?",
                 replan::ValidUtf8(e.what()));
    }
  }
  return broken == 0 ? 0 : 2;
}

}  // namespace

REPLAN_COMMAND(Tasks) {
  auto opts = std::make_shared<TasksOptions>();
  auto* sub = app.add_subcommand("tasks", "List the benchmark tasks: id, scene and instruction");
  sub->add_option("--dir", opts->dirs, "another folder of task files (repeatable)");
  return [opts]() -> int { return Run(*opts); };
}
