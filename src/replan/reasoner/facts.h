// Symbolic facts of the offline reasoner: atoms such as inside(blue_mug, fridge), their text
// form, and sets of them.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace replan::reasoner {

// pred(arg, ...), possibly negated ("not pred(...)").
struct Atom {
  std::string pred;
  std::vector<std::string> args;
  bool negated = false;

  // "not inside(a, b)".
  std::string Text() const;
  // The atom without its negation.
  Atom Positive() const;
  bool operator<(const Atom& o) const;
  bool operator==(const Atom& o) const;
};

// Parses "pred(a, b)" or "not pred(a)" (spaces free); nullopt when it is not of that shape.
std::optional<Atom> ParseAtom(const std::string& text);
// Parses each text; throws InputError naming `where` and the bad text.
std::vector<Atom> ParseAtoms(const std::vector<std::string>& texts, const std::string& where);
// Each atom's text.
std::vector<std::string> Texts(const std::vector<Atom>& atoms);

// Replaces each argument that is a key of `binding` by its value.
Atom Bind(const Atom& atom, const std::map<std::string, std::string>& binding);

// A set of positive ground facts.
class FactSet {
 public:
  void Add(const Atom& atom) { facts_.insert(atom.Positive()); }
  void Remove(const Atom& atom) { facts_.erase(atom.Positive()); }
  bool Has(const Atom& atom) const { return facts_.count(atom.Positive()) > 0; }
  // Facts of `pred` whose arguments match `args` ("*" matches anything).
  std::vector<Atom> Match(const std::string& pred, const std::vector<std::string>& args) const;
  const std::set<Atom>& all() const { return facts_; }
  bool operator<(const FactSet& o) const { return facts_ < o.facts_; }
  bool operator==(const FactSet& o) const { return facts_ == o.facts_; }

 private:
  std::set<Atom> facts_;
};

}  // namespace replan::reasoner
