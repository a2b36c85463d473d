// Every number in a task file has a range; a value outside it (or one that overflows) is an
// error naming the file, the line, the field and the range.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "replan/bench/task.h"
#include "replan/common/error.h"

namespace replan {
namespace {

struct NumberCase {
  std::string name;
  std::string yaml;      // lines appended to a valid task for the cabinet scene
  int line;              // where the error is
  std::string fragment;  // the field and the range
};

class TaskNumbers : public ::testing::TestWithParam<NumberCase> {};

const char* kHead = "id: numbers\nscene: cabinet\ninstruction: Open the cabinet.\n";  // 3 lines

TEST_P(TaskNumbers, OutOfRangeNamesTheFileLineFieldAndRange) {
  const NumberCase& c = GetParam();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("replan_numbers_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / (c.name + ".yaml");
  std::ofstream(file) << kHead << c.yaml
                      << (c.yaml.find("success:") == std::string::npos ? "success: true\n" : "");
  std::string message = "(no error)";
  try {
    LoadTask(file.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  std::filesystem::remove_all(dir);
  const std::string where = c.name + ".yaml:" + std::to_string(c.line) + ": ";
  EXPECT_NE(message.find(where), std::string::npos) << message;
  EXPECT_NE(message.find(c.fragment), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    EveryNumber, TaskNumbers,
    ::testing::Values(
        NumberCase{"settle_hour", "time_budget_s: 60\nsettle_s: 3600\n", 5,
                   "settle_s: must be within [0, 10] s, not 3600"},
        NumberCase{"settle_overflow", "time_budget_s: 60\nsettle_s: 1e9\n", 5,
                   "settle_s: must be within [0, 10] s"},
        NumberCase{"budget_huge", "time_budget_s: 1e300\n", 4,
                   "time_budget_s: must be within (0, 3600] s"},
        NumberCase{"pos_huge",
                   "time_budget_s: 60\ninitial:\n  objects:\n    yellow_cube: {pos: [1e308, 0, 0]}\n",
                   7, "initial.objects.yellow_cube.pos: must be within [-10, 10] m, not 1e+308"},
        NumberCase{"yaw_huge",
                   "time_budget_s: 60\ninitial:\n  objects:\n    yellow_cube: {yaw: 1e20}\n", 7,
                   "initial.objects.yellow_cube.yaw: must be within [-6.3, 6.3] rad"},
        NumberCase{"offset_huge",
                   "time_budget_s: 60\ninitial:\n  objects:\n"
                   "    yellow_cube: {on: red_block, offset: [0, -1e9]}\n",
                   7, "initial.objects.yellow_cube.offset: must be within [-10, 10] m"},
        NumberCase{"dx_huge",
                   "time_budget_s: 60\nrandomisation:\n  objects:\n"
                   "    yellow_cube: {dx: [-1e308, 1e308]}\n",
                   7, "randomisation.objects.yellow_cube.dx: must be within [-10, 10] m"},
        NumberCase{"yaw_range_huge",
                   "time_budget_s: 60\nrandomisation:\n  objects:\n"
                   "    yellow_cube: {yaw: [0, 100]}\n",
                   7, "randomisation.objects.yellow_cube.yaw: must be within [-6.3, 6.3] rad"},
        NumberCase{"pixels_huge", "time_budget_s: 60\nsuccess: visible(yellow_cube, 1e300)\n", 5,
                   "whole number within [1, 100000000]"}),
    [](const ::testing::TestParamInfo<NumberCase>& info) { return info.param.name; });

}  // namespace
}  // namespace replan
