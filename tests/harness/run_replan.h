// Runs the replan executable the way a user does, for tests of what it prints and returns.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace replan::testing {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// `replan ARGS` with stdin from /dev/null; ARGS go through the shell as written.
inline CliResult RunReplan(const std::string& args) {
  CliResult r;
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

}  // namespace replan::testing
