// A MuJoCo error in the replan executable is a message and a non-zero exit; MuJoCo's own
// handler would print "Press Enter to exit" and wait on stdin.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "run_replan.h"

namespace {
namespace fs = std::filesystem;

using replan::testing::RunReplan;
using Result = replan::testing::CliResult;

TEST(MujocoCli, AnErrorIsAMessageNotAPromptForEnter) {
  const fs::path png =
      fs::temp_directory_path() / ("replan_wide_" + std::to_string(getpid()) + ".png");
  const Result r = RunReplan(
      "render --scene " REPLAN_SOURCE_DIR "/tests/sim/data/wide_offscreen -o " + png.string());
  fs::remove(png);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("Press Enter"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("error: tests/sim/data/wide_offscreen/scene.xml: MuJoCo error:"),
            std::string::npos)
      << r.output;
}

}  // namespace
