#include "replan/common/search_path.h"

#include <cstdlib>

namespace replan {

std::vector<std::filesystem::path> SearchPath(const char* env_var, const std::string& source_subdir) {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv(env_var); env && *env) {
    const std::string list = env;
    size_t start = 0;
    while (start <= list.size()) {
      size_t end = list.find(':', start);
      if (end == std::string::npos) end = list.size();
      if (end > start) dirs.emplace_back(list.substr(start, end - start));
      start = end + 1;
    }
  }
  dirs.emplace_back(std::filesystem::path(REPLAN_SOURCE_DIR) / source_subdir);
  return dirs;
}

}  // namespace replan
