#include "replan/bench/solution.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>

#include "replan/common/error.h"
#include "replan/common/strings.h"

namespace replan {
namespace fs = std::filesystem;

namespace {

constexpr const char* kSolutionInfix = ".solution";

[[noreturn]] void Fail(const std::string& file, int line, const std::string& what) {
  throw InputError(fmt::format("{}:{}: {}", file, line, what));
}

// The file as shown in messages: relative to the source tree when inside it.
std::string DisplayPath(const fs::path& path) {
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(path, ec);
  const fs::path root = fs::weakly_canonical(fs::path(REPLAN_SOURCE_DIR), ec);
  if (ec) return path.string();
  const fs::path rel = abs.lexically_relative(root);
  return !rel.empty() && *rel.begin() != ".." ? rel.string() : abs.string();
}

// The one colour of `choice` other than `colour`, or "" when that is not exactly one colour.
std::string OtherColour(const ColourChoice& choice, const std::string& colour) {
  std::vector<std::string> others;
  for (const auto& c : choice.colours) {
    if (c != colour && std::find(others.begin(), others.end(), c) == others.end()) {
      others.push_back(c);
    }
  }
  return others.size() == 1 ? others[0] : "";
}

}  // namespace

fs::path SolutionFileFor(const fs::path& task_file) {
  return task_file.parent_path() / (task_file.stem().string() + kSolutionInfix + ".yaml");
}

bool IsSolutionFile(const fs::path& path) {
  return path.stem().extension() == kSolutionInfix;
}

Solution LoadSolution(const fs::path& path) {
  Solution solution;
  solution.file = DisplayPath(path);
  const std::string& file = solution.file;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw InputError(fmt::format("{}: cannot read the solution file", file));
  } catch (const YAML::Exception& e) {
    Fail(file, e.mark.line + 1, e.msg);
  }
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  const YAML::Node steps = root.IsMap() ? root["steps"] : YAML::Node();
  if (!steps.IsSequence() || steps.size() == 0) {
    Fail(file, root.Mark().line + 1, "steps: expected a non-empty list of {name, program}");
  }
  for (const YAML::Node& node : steps) {
    const int line = node.Mark().line + 1;
    if (!node.IsMap()) Fail(file, line, "steps: each step is a map with keys name, program");
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (key != "name" && key != "program") {
        Fail(file, kv.first.Mark().line + 1,
             fmt::format("steps: unknown key '{}'; valid keys: name, program", key));
      }
    }
    SolutionStep step;
    if (!node["name"].IsScalar()) Fail(file, line, "steps: name: expected a string");
    if (!node["program"].IsScalar()) Fail(file, line, "steps: program: expected a string");
    step.name = node["name"].as<std::string>();
    step.program = node["program"].as<std::string>();
    // A block scalar (`program: |`) starts on the line after its indicator.
    const YAML::Mark mark = node["program"].Mark();
    const bool block = mark.line < static_cast<int>(lines.size()) &&
                       mark.column < static_cast<int>(lines[mark.line].size()) &&
                       (lines[mark.line][mark.column] == '|' || lines[mark.line][mark.column] == '>');
    step.line = mark.line + 1 + (block ? 1 : 0);
    solution.steps.push_back(std::move(step));
  }
  return solution;
}

Solution LoadSolutionOf(const std::string& task_id_or_path) {
  return LoadSolution(SolutionFileFor(ResolveTaskFile(task_id_or_path)));
}

std::string ResolvePlaceholders(const SolutionStep& step, const std::string& file,
                                const std::vector<SceneObject>& objects, const Task& task) {
  auto lookup = [&](const std::string& key) -> std::string {
    const bool other = key.rfind("other:", 0) == 0;
    const std::string ref = other ? key.substr(6) : key;
    const size_t dot = ref.rfind('.');
    if (dot == std::string::npos || ref.substr(dot + 1) != "colour") return "";
    const std::string object = ref.substr(0, dot);
    for (size_t i = 0; i < objects.size(); ++i) {
      if (objects[i].name != object) continue;
      if (!other) return objects[i].colour;
      for (const ColourChoice& choice : task.colours) {
        if (choice.object == static_cast<int>(i)) return OtherColour(choice, objects[i].colour);
      }
    }
    return "";
  };
  auto valid = [&]() {
    std::vector<std::string> names;
    for (size_t i = 0; i < objects.size(); ++i) names.push_back("{" + objects[i].name + ".colour}");
    for (const ColourChoice& choice : task.colours) {
      if (choice.colours.size() == 2) names.push_back("{other:" + objects[choice.object].name + ".colour}");
    }
    return JoinNames(names);
  };
  std::string out;
  const std::string& text = step.program;
  int line = step.line;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] != '{') {
      out += text[i];
      continue;
    }
    const size_t close = text.find_first_of("}\n", i);
    if (close == std::string::npos || text[close] != '}') {
      Fail(file, line, "unterminated placeholder '{'; write {<object>.colour}");
    }
    const std::string key = text.substr(i + 1, close - i - 1);
    const std::string value = lookup(key);
    if (value.empty()) {
      Fail(file, line, fmt::format("unknown placeholder '{{{}}}'; valid placeholders: {}", key, valid()));
    }
    out += value;
    i = close;
  }
  return out;
}

}  // namespace replan
