// The offline reasoner end to end in real physics on a task of its own (not an RC task, no
// change to code or data made for it): a colour described by negation. The goal parser picks
// the cube that is not red, the planner plans one carry, the MPC carries it onto the crate, the
// verifier confirms from a fresh look, and the task's predicate agrees.
#include <gtest/gtest.h>

#include <filesystem>

#include "replan/agent/replan_loop.h"
#include "replan/agent/world_executor.h"
#include "replan/bench/task.h"
#include "replan/harness/roles_factory.h"

namespace replan {
namespace {

TEST(OfflineAgent, PutsTheCubeThatIsNotRedOnTheCrate) {
  const Task task = LoadTask(std::string(REPLAN_SOURCE_DIR) + "/tests/reasoner/data/not_red_cube.yaml");
  WorldExecutorSettings settings;
  settings.image_width = 640;
  settings.image_height = 480;
  WorldExecutor executor(task, 0, settings);
  std::vector<nlohmann::json> events;
  Trace trace;
  trace.SetObserver([&](const nlohmann::json& e) { events.push_back(e); });
  RunContext context(trace, 200);
  RoleOptions options;
  options.backend = Backend::kOffline;
  options.objects = executor.Objects();
  auto roles = MakeRoles(options, context);
  ReplanLoop loop({}, roles->roles(), executor, context);
  RunSummary summary = loop.Run(task.instruction);

  EXPECT_TRUE(summary.agent_success);
  EXPECT_TRUE(executor.TaskSucceeded());
  std::vector<std::string> subtasks;
  for (const auto& e : events) {
    if (e.value("event", "") == "subtask") subtasks.push_back(e["subtask"]);
  }
  ASSERT_FALSE(subtasks.empty());
  EXPECT_EQ(subtasks.front(), "put yellow_cube on crate");
  EXPECT_GT(summary.roles.at("planner").calls, 0);
  EXPECT_EQ(summary.roles.count("translator"), 1u);
}

}  // namespace
}  // namespace replan
