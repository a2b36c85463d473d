// Instruction -> goal: a conjunction of atoms over catalogue names ("inside(blue_mug,
// fridge)"), grounded through colours, categories and their synonyms, descriptions,
// parts ("the left door"), and relative references ("the cube with the same colour as the
// crate", "the cube whose colour differs from the crate", "the cube that is not red").
#pragma once

#include <map>
#include <string>
#include <vector>

#include "replan/reasoner/catalogue.h"
#include "replan/reasoner/facts.h"

namespace replan::reasoner {

// Perceived sizes (metres along an object's longest axis) by object, to tell "the small
// cabinet" from a large one.
using Sizes = std::map<std::string, double>;

struct Goal {
  std::vector<Atom> atoms;  // all must hold
  // "inside(blue_mug, fridge) and not open(microwave)".
  std::string Text() const;
};

class GoalParser {
 public:
  // `catalogue` must outlive the parser.
  explicit GoalParser(const Catalogue& catalogue) : catalogue_(catalogue) {}

  // The goal `instruction` asks for. Throws InputError saying which words were not understood
  // and what is known (verbs, object names, the closest names).
  // `sizes` (may be null) settles size words among candidates that fit otherwise.
  Goal Parse(const std::string& instruction, const Sizes* sizes = nullptr) const;

  // The catalogue name (object, articulation or part) a noun phrase means; "" when none or
  // when it is ambiguous (then `why` says so).
  std::string Ground(const std::vector<std::string>& words, std::string* why = nullptr,
                     const Sizes* sizes = nullptr) const;

 private:
  // Candidates every word of `words` fits, best first, with how many words each matched.
  std::vector<std::string> Candidates(const std::vector<std::string>& words,
                                      std::string* why) const;
  bool Fits(const std::string& word, const std::string& name) const;

  const Catalogue& catalogue_;
};

}  // namespace replan::reasoner
