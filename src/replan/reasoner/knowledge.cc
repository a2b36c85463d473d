#include "replan/reasoner/knowledge.h"

#include <fmt/format.h>

#include <algorithm>

#include "replan/agent/lexicon.h"
#include "replan/common/error.h"
#include "replan/common/yaml_util.h"

namespace replan::reasoner {

namespace {

// Where an entry sits, for messages: "categories.yaml:12".
std::string At(const std::string& file, const YAML::Node& node) {
  return fmt::format("{}:{}", file, node.Mark().line + 1);
}

std::vector<std::string> StringList(const YAML::Node& node, const std::string& where) {
  std::vector<std::string> out;
  if (IsAbsent(node)) return out;
  if (!node.IsSequence()) throw InputError(where + ": must be a list of strings");
  for (const auto& item : node) {
    if (!item.IsScalar() || item.as<std::string>().empty()) {
      throw InputError(At(where.substr(0, where.find(':')), item) + ": must be a non-empty string");
    }
    out.push_back(item.as<std::string>());
  }
  return out;
}

std::set<std::string> StringSet(const YAML::Node& node, const std::string& where) {
  auto list = StringList(node, where);
  return {list.begin(), list.end()};
}

void LoadCategories(KnowledgeBase& kb, const std::filesystem::path& path) {
  const std::string file = path.filename().string();
  YAML::Node root = LoadYamlFile(path, file);
  const YAML::Node cats = root["categories"];
  if (!cats || !cats.IsMap()) throw InputError(file + ": needs a map 'categories'");
  for (const auto& entry : cats) {
    Category c;
    c.name = entry.first.as<std::string>();
    const std::string where = At(file, entry.first);
    if (auto bad = FindUnknownKey(entry.second, {"affords", "synonyms", "similar"})) {
      throw InputError(where + ": " +
                       UnknownKeyMessage(bad->first, {"affords", "synonyms", "similar"}));
    }
    c.affords = StringSet(entry.second["affords"], where);
    c.synonyms = StringList(entry.second["synonyms"], where);
    c.similar = StringList(entry.second["similar"], where);
    kb.categories[c.name] = std::move(c);
  }
}

void LoadLanguage(KnowledgeBase& kb, const std::filesystem::path& path) {
  const std::string file = path.filename().string();
  YAML::Node root = LoadYamlFile(path, file);
  const std::vector<std::string> keys = {"goals",        "relations", "ignore",    "sides",
                                         "grasp_parts",  "inside_parts", "top_parts", "capacity",
                                         "sizes",        "colours",   "part_words"};
  if (auto bad = FindUnknownKey(root, keys)) {
    throw InputError(At(file, bad->second) + ": " + UnknownKeyMessage(bad->first, keys));
  }
  for (const auto& g : root["goals"]) {
    GoalForm form;
    const std::string where = At(file, g);
    form.verbs = StringList(g["verbs"], where);
    form.joins = StringList(g["joins"], where);
    // The template with its slots filled must be an atom.
    auto probe = [](const std::string& goal) {
      std::string filled;
      for (size_t i = 0; i < goal.size(); ++i) {
        if (goal[i] == '{' && i + 2 < goal.size() && goal[i + 2] == '}') {
          filled.push_back('x');
          i += 2;
        } else {
          filled.push_back(goal[i]);
        }
      }
      return ParseAtom(filled).has_value();
    };
    if (!g["goal"] || !probe(g["goal"].as<std::string>())) {
      throw InputError(where + ": a goal form needs 'goal: pred({0}, ...)'");
    }
    form.goal = g["goal"].as<std::string>();
    if (form.verbs.empty()) throw InputError(where + ": a goal form needs at least one verb");
    kb.goals.push_back(std::move(form));
  }
  const YAML::Node rel = root["relations"];
  kb.same_colour = StringList(rel["same_colour"], At(file, rel));
  kb.different_colour = StringList(rel["different_colour"], At(file, rel));
  kb.not_colour = StringList(rel["not_colour"], At(file, rel));
  kb.ignore = StringSet(root["ignore"], file);
  kb.sides = StringSet(root["sides"], file);
  kb.grasp_parts = StringSet(root["grasp_parts"], file);
  kb.inside_parts = StringSet(root["inside_parts"], file);
  kb.top_parts = StringSet(root["top_parts"], file);
  kb.colours = StringSet(root["colours"], file);
  kb.small_words = StringSet(root["sizes"]["small"], file);
  kb.large_words = StringSet(root["sizes"]["large"], file);
  for (const auto& c : root["capacity"]) {
    CapacityRule rule;
    rule.phrases = StringList(c["phrases"], At(file, c));
    rule.objects = c["objects"] ? c["objects"].as<int>() : 0;
    if (rule.objects <= 0) throw InputError(At(file, c) + ": 'objects' must be a positive integer");
    kb.capacity.push_back(std::move(rule));
  }
}

void LoadOperators(KnowledgeBase& kb, const std::filesystem::path& path) {
  const std::string file = path.filename().string();
  YAML::Node root = LoadYamlFile(path, file);
  const std::vector<std::string> keys = {"name", "params", "pre", "add", "del",
                                         "unlock", "subtask", "program"};
  const std::set<std::string> types = {"door",    "actuator", "movable",         "heavy",
                                       "container", "support", "pressure_sensor", "thing"};
  for (const auto& o : root["operators"]) {
    const std::string where = At(file, o);
    if (auto bad = FindUnknownKey(o, keys)) {
      throw InputError(where + ": " + UnknownKeyMessage(bad->first, keys));
    }
    Operator op;
    if (!o["name"] || !o["subtask"] || !o["program"]) {
      throw InputError(where + ": an operator needs name, subtask and program");
    }
    op.name = o["name"].as<std::string>();
    for (const auto& p : o["params"]) {
      if (!p.IsSequence() || p.size() != 2) {
        throw InputError(At(file, p) + ": a parameter is [variable, type]");
      }
      std::string type = p[1].as<std::string>();
      if (!types.count(type)) {
        throw InputError(fmt::format("{}: unknown parameter type '{}'; valid types: {}",
                                     At(file, p), type, fmt::join(types, ", ")));
      }
      op.params.emplace_back(p[0].as<std::string>(), type);
    }
    op.pre = ParseAtoms(StringList(o["pre"], where), where);
    op.add = ParseAtoms(StringList(o["add"], where), where);
    op.del = ParseAtoms(StringList(o["del"], where), where);
    op.unlock = o["unlock"] ? o["unlock"].as<std::string>() : "";
    op.subtask = o["subtask"].as<std::string>();
    op.program = o["program"].as<std::string>();
    kb.operators.push_back(std::move(op));
  }
  if (kb.operators.empty()) throw InputError(file + ": no operators");
}

void LoadFailures(KnowledgeBase& kb, const std::filesystem::path& path) {
  const std::string file = path.filename().string();
  YAML::Node root = LoadYamlFile(path, file);
  // The perceiver answers these kinds of question; the patterns are the data's.
  const std::vector<std::string> kinds = {"blocking", "state", "unlockers", "contents", "where"};
  for (const auto& q : root["questions"]) {
    const std::string kind = q.first.as<std::string>();
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
      throw InputError(fmt::format("{}: unknown question kind '{}'; valid kinds: {}",
                                   At(file, q.first), kind, fmt::join(kinds, ", ")));
    }
    kb.questions[kind] = q.second.as<std::string>();
  }
  for (const auto& kind : kinds) {
    if (!kb.questions.count(kind)) {
      throw InputError(fmt::format("{}: 'questions' needs a pattern for '{}'", file, kind));
    }
  }
  for (const auto& a : root["ask"]) {
    const std::string op = a.first.as<std::string>();
    if (!kb.FindOperator(op)) {
      throw InputError(fmt::format("{}: 'ask' names unknown operator '{}'", At(file, a.first), op));
    }
    for (const auto& item : a.second) {
      const std::string kind = item[0].as<std::string>();
      if (!kb.questions.count(kind)) {
        throw InputError(fmt::format("{}: unknown question kind '{}'", At(file, item), kind));
      }
      kb.ask[op].emplace_back(kind, item.size() > 1 ? item[1].as<std::string>() : "");
    }
  }
  for (const auto& h : root["hypotheses"]) {
    const std::string where = At(file, h);
    Hypothesis hyp;
    hyp.failed = h["failed"].as<std::string>();
    hyp.conditions = ParseAtoms(StringList(h["if"], where), where);
    hyp.then = ParseAtoms(StringList(h["then"], where), where);
    kb.hypotheses.push_back(std::move(hyp));
  }
}

}  // namespace

std::filesystem::path KnowledgeBase::DefaultDir() { return KnowledgeDir(); }

KnowledgeBase KnowledgeBase::Load(const std::filesystem::path& dir) {
  KnowledgeBase kb;
  kb.dir = dir;
  for (const char* name : {"categories.yaml", "language.yaml", "operators.yaml", "failures.yaml"}) {
    if (!std::filesystem::exists(dir / name)) {
      throw InputError(fmt::format("the reasoner's knowledge folder '{}' has no {}", dir.string(),
                                   name));
    }
  }
  LoadCategories(kb, dir / "categories.yaml");
  LoadLanguage(kb, dir / "language.yaml");
  LoadOperators(kb, dir / "operators.yaml");
  LoadFailures(kb, dir / "failures.yaml");
  for (const auto& [name, c] : kb.categories) {
    for (const auto& s : c.synonyms) kb.synonym_of_.emplace(s, name);
  }
  return kb;
}

std::string KnowledgeBase::CategoryOf(const std::string& word) const {
  if (categories.count(word)) return word;
  // Plurals: "cubes", "boxes".
  if (word.size() > 2 && word.back() == 's') {
    std::string singular = word.substr(0, word.size() - 1);
    if (categories.count(singular)) return singular;
    if (word.size() > 3 && word.compare(word.size() - 2, 2, "es") == 0 &&
        categories.count(word.substr(0, word.size() - 2))) {
      return word.substr(0, word.size() - 2);
    }
  }
  auto it = synonym_of_.find(word);
  return it == synonym_of_.end() ? "" : it->second;
}

std::string KnowledgeBase::ResolveCategoryPhrase(const std::string& phrase) const {
  std::string c = CategoryOf(phrase);
  if (!c.empty()) return c;
  std::string underscored = phrase;
  for (char& ch : underscored) {
    if (ch == ' ') ch = '_';
  }
  return CategoryOf(underscored);
}

bool KnowledgeBase::Affords(const std::string& category, const std::string& affordance) const {
  const Category* c = FindCategory(category);
  return c && c->affords.count(affordance) > 0;
}

const Category* KnowledgeBase::FindCategory(const std::string& name) const {
  auto it = categories.find(name);
  if (it != categories.end()) return &it->second;
  const std::string resolved = CategoryOf(name);
  it = categories.find(resolved);
  return it == categories.end() ? nullptr : &it->second;
}

const Operator* KnowledgeBase::FindOperator(const std::string& name) const {
  for (const auto& op : operators) {
    if (op.name == name) return &op;
  }
  return nullptr;
}

}  // namespace replan::reasoner
