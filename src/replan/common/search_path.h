// Where bare names of scenes and tasks are looked up.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace replan {

// The folders named by the colon-separated environment variable `env_var` (when set), then
// `<source tree>/<source_subdir>`.
std::vector<std::filesystem::path> SearchPath(const char* env_var, const std::string& source_subdir);

}  // namespace replan
