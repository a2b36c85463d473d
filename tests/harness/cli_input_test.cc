// The replan executable says what is wrong, with a non-zero exit, when a command is given
// something it cannot use: a task folder that does not exist, a report with no records.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "replan/common/strings.h"

#include "run_replan.h"

namespace {
namespace fs = std::filesystem;

using replan::testing::RunReplan;
using Result = replan::testing::CliResult;

TEST(CliInput, TasksWithAMissingFolderFails) {
  const Result r = RunReplan("tasks --dir /nonexistent/replan_tasks");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--dir: '/nonexistent/replan_tasks' is not a folder"), std::string::npos)
      << r.output;
}

TEST(CliInput, TheTaskListIsValidUtf8WithOneLinePerTask) {
  const fs::path dir = fs::temp_directory_path() / ("replan_names_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "zz_lines.yaml") << "id: zz_lines\nscene: cabinet\n"
                                       << "instruction: \"two\\nlines\"\n"
                                       << "time_budget_s: 60\nsuccess: true\n";
  std::ofstream(dir / "zz_bytes.yaml") << "id: zz_bytes\nscene: cabinet\n"
                                       << "instruction: bad \xff byte\n"
                                       << "time_budget_s: 60\nsuccess: true\n";
  const Result r = RunReplan("tasks --dir " + dir.string());
  fs::remove_all(dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(replan::IsValidUtf8(r.output)) << r.output;
  EXPECT_NE(r.output.find("zz_lines cabinet        two\\nlines\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("zz_bytes cabinet        bad \\xff byte\n"), std::string::npos)
      << r.output;
}

TEST(CliInput, MotionSuiteReportWithoutRecordsFails) {
  const fs::path dir = fs::temp_directory_path() / ("replan_report_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const Result r = RunReplan("motion-suite --report --quiet --tasks t1 --out " +
                             (dir / "suite.md").string());
  fs::remove_all(dir);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--report: no records"), std::string::npos) << r.output;
}

}  // namespace
