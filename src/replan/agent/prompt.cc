#include "replan/agent/prompt.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "replan/common/error.h"

namespace replan {

std::filesystem::path PromptDir() {
  if (const char* dir = std::getenv("REPLAN_PROMPTS"); dir && *dir) return dir;
  return std::filesystem::path(REPLAN_SOURCE_DIR) / "prompts";
}

PromptTemplate ParsePrompt(const std::string& text, const std::string& file) {
  const std::string kSystem = "## system\n";
  const std::string kUser = "## user\n";
  PromptTemplate out;
  out.file = file;
  size_t user = text.find(kUser);
  if (user == std::string::npos) {
    throw InputError(fmt::format("{}: no '## user' section (a line '## user' starts the message)",
                                 file));
  }
  size_t system = text.find(kSystem);
  if (system != std::string::npos && system < user) {
    out.system = text.substr(system + kSystem.size(), user - system - kSystem.size());
  }
  out.user = text.substr(user + kUser.size());
  auto trim = [](std::string s) {
    size_t b = s.find_first_not_of(" \n");
    size_t e = s.find_last_not_of(" \n");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  out.system = trim(out.system);
  out.user = trim(out.user);
  return out;
}

PromptTemplate LoadPrompt(const std::string& name) {
  std::filesystem::path path = PromptDir() / (name + ".md");
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("cannot read prompt template '{}'", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ParsePrompt(ss.str(), "prompts/" + name + ".md");
}

std::string FillPrompt(const std::string& text, const std::map<std::string, std::string>& values,
                       const std::string& file) {
  std::string out;
  size_t pos = 0;
  while (true) {
    size_t open = text.find("{{", pos);
    if (open == std::string::npos) break;
    size_t close = text.find("}}", open + 2);
    if (close == std::string::npos) break;
    std::string name = text.substr(open + 2, close - open - 2);
    auto it = values.find(name);
    if (it == values.end()) {
      throw std::logic_error(fmt::format("{}: no value for placeholder {{{{{}}}}}", file, name));
    }
    out += text.substr(pos, open - pos);
    out += it->second;
    pos = close + 2;
  }
  out += text.substr(pos);
  return out;
}

}  // namespace replan
