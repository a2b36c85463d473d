// The offline reasoner's general knowledge, read from the data files in its knowledge folder
// (categories.yaml, language.yaml, operators.yaml, failures.yaml): categories and what they
// afford, how instructions are worded, the planner's operators with their reward-program
// templates, and what to ask and believe when a step fails. Nothing in it names a scene.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "replan/reasoner/facts.h"

namespace replan::reasoner {

struct Category {
  std::string name;                  // e.g. "cabinet"
  std::set<std::string> affords;     // e.g. container, articulated
  std::vector<std::string> synonyms; // e.g. "cupboard"
  std::vector<std::string> similar;  // nouns used loosely for it, e.g. "box" for a cube
};

// One way of wording a goal: verbs, the words joining its two noun phrases, the goal template.
struct GoalForm {
  std::vector<std::string> verbs;    // single words or phrases, lower case
  std::vector<std::string> joins;    // empty: the goal has one noun phrase
  std::string goal;                  // e.g. "inside({0}, {1})"
};

struct Operator {
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;  // (variable, type)
  std::vector<Atom> pre, add, del;
  std::string unlock;      // variable whose may_unlock facts it acts on, or ""
  std::string subtask;     // e.g. "open {a}"
  std::string program;     // reward-program template
};

struct Hypothesis {
  std::string failed;            // operator name
  std::vector<Atom> conditions;  // all must hold
  std::vector<Atom> then;        // believed when they do
};

struct CapacityRule {
  std::vector<std::string> phrases;
  int objects = 0;
};

class KnowledgeBase {
 public:
  // Reads the four files of `dir`; throws InputError naming the file and the bad entry.
  static KnowledgeBase Load(const std::filesystem::path& dir);
  // KnowledgeDir() (agent/lexicon.h): $REPLAN_KNOWLEDGE when set, else the source tree's
  // src/replan/reasoner/knowledge.
  static std::filesystem::path DefaultDir();

  // The category `word` names (a category or a synonym; "" when none). Multi-word synonyms
  // are matched by ResolveCategoryPhrase.
  std::string CategoryOf(const std::string& word) const;
  // The category of a phrase of one or more words ("" when none).
  std::string ResolveCategoryPhrase(const std::string& phrase) const;
  // Whether category `category` affords `affordance`.
  bool Affords(const std::string& category, const std::string& affordance) const;
  const Category* FindCategory(const std::string& name) const;
  const Operator* FindOperator(const std::string& name) const;

  std::map<std::string, Category> categories;
  std::vector<GoalForm> goals;
  std::vector<std::string> same_colour, different_colour, not_colour;  // relation phrases
  std::set<std::string> ignore;
  std::set<std::string> sides, grasp_parts, inside_parts, top_parts, colours;
  std::set<std::string> small_words, large_words;
  std::vector<CapacityRule> capacity;
  std::vector<Operator> operators;
  std::map<std::string, std::string> questions;  // kind -> pattern with {0}
  // operator -> (question kind, parameter variable or "")
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> ask;
  std::vector<Hypothesis> hypotheses;
  std::filesystem::path dir;

 private:
  std::map<std::string, std::string> synonym_of_;  // synonym phrase -> category
};

}  // namespace replan::reasoner
