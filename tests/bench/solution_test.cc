// Reference solutions: every program validates in its scene; placeholders resolve per seed.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "replan/bench/solution.h"
#include "replan/bench/task_instance.h"
#include "replan/common/error.h"
#include "replan/control/cost.h"
#include "replan/control/reward_program.h"
#include "replan/sim/world.h"

namespace replan {
namespace {
namespace fs = std::filesystem;

const fs::path kTaskDir = fs::path(REPLAN_SOURCE_DIR) / "tasks" / "rc";
const fs::path kBeyondDir = fs::path(REPLAN_SOURCE_DIR) / "tasks" / "beyond";

TEST(Solution, EveryTaskHasOneAndTaskListsSkipIt) {
  const auto files = ListTaskFiles({kTaskDir});
  ASSERT_EQ(files.size(), 8u);
  for (const auto& file : files) {
    EXPECT_FALSE(IsSolutionFile(file)) << file;
    EXPECT_TRUE(fs::is_regular_file(SolutionFileFor(file))) << SolutionFileFor(file);
  }
}

TEST(Solution, EveryProgramValidatesInItsSceneForTwoSeeds) {
  const auto beyond = ListTaskFiles({kBeyondDir});
  EXPECT_GE(beyond.size(), 5u);  // the motion suite's second table
  for (const auto& file : ListTaskFiles({kTaskDir, kBeyondDir})) {
    const Task task = LoadTask(file.string());
    const Solution solution = LoadSolution(SolutionFileFor(file));
    ASSERT_FALSE(solution.steps.empty()) << solution.file;
    World world(*task.scene);
    TaskInstance instance(task, world);
    const ProgramNames names = NamesOf(*task.scene);
    for (uint64_t seed : {0u, 1u}) {
      instance.Reset(seed);
      for (const SolutionStep& step : solution.steps) {
        SCOPED_TRACE(fmt::format("{}:{} seed {} '{}'", solution.file, step.line, seed, step.name));
        EXPECT_FALSE(step.name.empty());
        const std::string text = ResolvePlaceholders(step, solution.file, instance.Objects(), task);
        const ParseResult result = ParseRewardProgram(text, names);
        EXPECT_TRUE(result.ok()) << FormatProgramErrors(result.errors());
      }
    }
  }
}

// The first seed whose crate has `colour`.
uint64_t SeedWithCrate(TaskInstance& instance, const std::string& colour) {
  for (uint64_t seed = 0; seed < 50; ++seed) {
    instance.Reset(seed);
    for (const auto& o : instance.Objects()) {
      if (o.name == "crate" && o.colour == colour) return seed;
    }
  }
  ADD_FAILURE() << "no seed with a " << colour << " crate";
  return 0;
}

TEST(Solution, CrateColourPicksTheMatchingAndTheWrongCube) {
  const Task task = LoadTask("t7");
  const Solution solution = LoadSolutionOf("t7");
  World world(*task.scene);
  TaskInstance instance(task, world);
  for (const std::string colour : {"red", "yellow"}) {
    SeedWithCrate(instance, colour);
    const std::string other = colour == "red" ? "yellow" : "red";
    const std::string remove =
        ResolvePlaceholders(solution.steps[0], solution.file, instance.Objects(), task);
    const std::string place =
        ResolvePlaceholders(solution.steps[1], solution.file, instance.Objects(), task);
    EXPECT_NE(remove.find("\"palm\", \"" + other + "_cube\""), std::string::npos) << remove;
    EXPECT_NE(place.find("\"palm\", \"" + colour + "_cube\""), std::string::npos) << place;
  }
}

TEST(Solution, RedCrateInT6YieldsTheRedCube) {
  const Task task = LoadTask("t6");
  const Solution solution = LoadSolutionOf("t6");
  World world(*task.scene);
  TaskInstance instance(task, world);
  SeedWithCrate(instance, "red");
  const std::string text =
      ResolvePlaceholders(solution.steps[0], solution.file, instance.Objects(), task);
  EXPECT_NE(text.find("minimize_l2_distance_reward(\"red_cube\", \"crate_inside\""),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find('{'), std::string::npos);
}

TEST(Solution, UnknownPlaceholderNamesFileAndLine) {
  const fs::path file = fs::temp_directory_path() / "replan_bad.solution.yaml";
  std::ofstream(file) << "# a comment\n"
                         "steps:\n"
                         "  - name: place\n"
                         "    program: |\n"
                         "      minimize_l2_distance_reward(\"palm\", \"{crate.colour}_cube\")\n"
                         "      minimize_l2_distance_reward(\"{crate.color}_cube\", \"crate_inside\", "
                         "primary_reward=True)\n";
  const Task task = LoadTask("t6");
  const Solution solution = LoadSolution(file);
  ASSERT_EQ(solution.steps.size(), 1u);
  EXPECT_EQ(solution.steps[0].line, 5);
  try {
    ResolvePlaceholders(solution.steps[0], solution.file, task.scene->objects(), task);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(solution.file + ":6: unknown placeholder '{crate.color}'"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("{crate.colour}"), std::string::npos) << what;
  }
  fs::remove(file);
}

TEST(Solution, MalformedFileNamesTheLine) {
  const fs::path file = fs::temp_directory_path() / "replan_bad_key.solution.yaml";
  std::ofstream(file) << "steps:\n  - name: a\n    programme: x\n";
  try {
    LoadSolution(file);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3: steps: unknown key 'programme'"), std::string::npos)
        << e.what();
  }
  fs::remove(file);
}

}  // namespace
}  // namespace replan
