// Task files: the eight RC tasks load; every error class names the file, the line, the field and
// the valid choices.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "replan/bench/task.h"
#include "replan/common/error.h"

namespace replan {
namespace {

const std::string kData = std::string(REPLAN_SOURCE_DIR) + "/tests/bench/data/";

// The message of the InputError that loading `file` (under tests/bench/data/) throws.
std::string LoadError(const std::string& file) {
  try {
    LoadTask(kData + file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

struct ErrorCase {
  std::string file;
  int line;
  std::vector<std::string> fragments;  // field, what was wrong, the valid choices
};

class TaskFileErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(TaskFileErrors, NameTheFileLineFieldAndValidChoices) {
  const ErrorCase& c = GetParam();
  const std::string message = LoadError(c.file);
  const std::string where = "tests/bench/data/" + c.file + ":" + std::to_string(c.line) + ":";
  EXPECT_EQ(message.rfind(where, 0), 0u) << message;
  for (const std::string& fragment : c.fragments) {
    EXPECT_NE(message.find(fragment), std::string::npos)
        << "'" << fragment << "' not in: " << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryClass, TaskFileErrors,
    ::testing::Values(
        ErrorCase{"unknown_object.yaml",
                  7,
                  {"randomisation.objects:", "unknown object 'yelow_cub' in scene 'cabinet'",
                   "closest objects: yellow_cube"}},
        ErrorCase{"unknown_key.yaml",
                  4,
                  {"unknown key 'sucess' (did you mean 'success'?)", "valid keys: id, scene"}},
        ErrorCase{"missing_key.yaml", 1, {"missing required key 'instruction'"}},
        ErrorCase{"bad_predicate.yaml",
                  5,
                  {"success: column 33: unknown function 'opn' (did you mean 'on'?)",
                   "valid functions: joint, fraction, distance, on, inside, visible, same_colour"}},
        ErrorCase{"bad_range.yaml",
                  7,
                  {"randomisation.objects.yellow_cube.dx:", "range [0.04, -0.04] has lo > hi"}},
        ErrorCase{"unknown_colour.yaml",
                  6,
                  {"randomisation.colours.yellow_cube:", "unknown colour 'magenta'",
                   "valid colours: red, yellow"}},
        ErrorCase{"unknown_scene.yaml",
                  2,
                  {"scene:", "scene 'cabnet' not found", "closest scenes: cabinet"}},
        ErrorCase{"unknown_articulation.yaml",
                  5,
                  {"mechanisms[0].lock:", "unknown articulation 'wooden_cabinet_rigth_door'",
                   "closest articulations: wooden_cabinet_right_door"}},
        ErrorCase{"fixed_object.yaml",
                  6,
                  {"initial.objects:", "object 'wooden_cabinet' is fixed",
                   "movable objects: yellow_cube, red_block"}},
        ErrorCase{"visible_lock.yaml",
                  6,
                  {"mechanisms[0].unlocked_while:", "visible() is only allowed in 'success'"}},
        ErrorCase{"bad_number.yaml", 5, {"time_budget_s:", "must be a number, not 'soon'"}},
        ErrorCase{
            "list_instruction.yaml", 4, {"instruction:", "must be a non-empty string, not a list"}},
        ErrorCase{"joint_out_of_range.yaml",
                  6,
                  {"initial.joints.wooden_cabinet_right_door:",
                   "value 2.5 is outside the joint's range [0, 1.75]"}}),
    [](const ::testing::TestParamInfo<ErrorCase>& info) {
      std::string name = info.param.file.substr(0, info.param.file.find('.'));
      for (char& ch : name) {
        if (ch == '_') ch = 'X';
      }
      return name;
    });

TEST(TaskFile, YamlSyntaxErrorsNameTheFileAndLine) {
  const std::string message = LoadError("bad_syntax.yaml");
  EXPECT_EQ(message.rfind("tests/bench/data/bad_syntax.yaml:", 0), 0u) << message;
}

TEST(TaskFile, PredicateErrorsPointAtTheColumn) {
  const std::string message = LoadError("bad_predicate.yaml");
  // The text, then a caret under 'opn'.
  EXPECT_NE(message.find("joint(wooden_cabinet) >= 1.4 or opn(wooden_cabinet)\n    " +
                         std::string(32, ' ') + "^"),
            std::string::npos)
      << message;
}

TEST(TaskFile, UnknownIdsListTheKnownTasks) {
  try {
    LoadTask("t99");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("known tasks: t1, t2, t3"), std::string::npos) << e.what();
  }
}

TEST(TaskFile, BareIdsFindTheBenchmarkTasks) {
  const Task task = LoadTask("t3");
  EXPECT_EQ(task.id, "t3");
  EXPECT_EQ(task.scene->name(), "cabinet");
  EXPECT_EQ(task.instruction, "Place the yellow cube inside the wooden cabinet.");
  ASSERT_EQ(task.placements.size(), 1u);
  EXPECT_EQ(task.scene->objects()[task.placements[0].object].name, "red_block");
  EXPECT_GT(task.time_budget_s, 0);
}

TEST(TaskFile, EveryBenchmarkTaskLoads) {
  const auto files = ListTaskFiles({std::string(REPLAN_SOURCE_DIR) + "/tasks/rc"});
  ASSERT_GE(files.size(), 3u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(LoadTask(file.string()));
  }
}

TEST(TaskFile, ListsSortByNumber) {
  const auto files = ListTaskFiles({std::string(REPLAN_SOURCE_DIR) + "/tasks/rc"});
  ASSERT_GE(files.size(), 2u);
  EXPECT_EQ(files[0].stem(), "t1");
  EXPECT_EQ(files[1].stem(), "t2");
}

}  // namespace
}  // namespace replan
