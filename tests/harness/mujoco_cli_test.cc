// A MuJoCo error in the replan executable is a message and a non-zero exit; MuJoCo's own
// handler would print "Press Enter to exit" and wait on stdin.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {
namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result RunReplan(const std::string& args) {
  Result r;
  const std::string command = std::string(REPLAN_BINARY) + " " + args + " 2>&1 </dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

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
