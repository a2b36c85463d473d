// General words for household things, shared by both role backends: which nouns may stand for
// each other and which words are colours. Read from the knowledge folder's data files
// (categories.yaml: each category with its synonyms and loosely similar nouns; language.yaml:
// part words that may stand for each other, colour words), never written in code.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace replan {

struct Lexicon {
  std::vector<std::set<std::string>> groups;  // single words that may stand for each other
  std::set<std::string> colours;

  // Reads `dir`'s categories.yaml and language.yaml; throws InputError naming the file.
  static Lexicon Load(const std::filesystem::path& dir);
  // Loaded once from KnowledgeDir().
  static const Lexicon& Default();
};

// The knowledge folder: $REPLAN_KNOWLEDGE when set, else the source tree's
// src/replan/reasoner/knowledge.
std::filesystem::path KnowledgeDir();

}  // namespace replan
