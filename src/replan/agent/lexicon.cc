#include "replan/agent/lexicon.h"

#include <cstdlib>

#include "replan/common/error.h"
#include "replan/common/yaml_util.h"

namespace replan {

namespace {

bool SingleWord(const std::string& s) {
  return !s.empty() && s.find_first_of(" _-") == std::string::npos;
}

void AddWords(std::set<std::string>& group, const YAML::Node& list) {
  if (!list || !list.IsSequence()) return;
  for (const auto& w : list) {
    if (w.IsScalar() && SingleWord(w.as<std::string>())) group.insert(w.as<std::string>());
  }
}

}  // namespace

std::filesystem::path KnowledgeDir() {
  if (const char* env = std::getenv("REPLAN_KNOWLEDGE"); env && *env) return env;
  return std::filesystem::path(REPLAN_SOURCE_DIR) / "src/replan/reasoner/knowledge";
}

Lexicon Lexicon::Load(const std::filesystem::path& dir) {
  Lexicon lexicon;
  const YAML::Node categories = LoadYamlFile(dir / "categories.yaml", "categories.yaml")["categories"];
  if (!categories || !categories.IsMap()) throw InputError("categories.yaml: needs a map 'categories'");
  for (const auto& entry : categories) {
    std::set<std::string> group = {entry.first.as<std::string>()};
    AddWords(group, entry.second["synonyms"]);
    AddWords(group, entry.second["similar"]);
    if (group.size() > 1) lexicon.groups.push_back(std::move(group));
  }
  const YAML::Node language = LoadYamlFile(dir / "language.yaml", "language.yaml");
  for (const auto& list : language["part_words"]) {
    std::set<std::string> group;
    AddWords(group, list);
    if (group.size() > 1) lexicon.groups.push_back(std::move(group));
  }
  for (const auto& c : language["colours"]) lexicon.colours.insert(c.as<std::string>());
  return lexicon;
}

const Lexicon& Lexicon::Default() {
  static const Lexicon lexicon = Load(KnowledgeDir());
  return lexicon;
}

}  // namespace replan
