#include "replan/reasoner/facts.h"

#include <fmt/format.h>

#include <cctype>
#include <tuple>

#include "replan/common/error.h"
#include "replan/common/strings.h"

namespace replan::reasoner {

namespace {

std::string Trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\n");
  size_t e = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

bool IsName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '*' && c != '.') {
      return false;
    }
  }
  return true;
}

}  // namespace

std::string Atom::Text() const {
  return fmt::format("{}{}({})", negated ? "not " : "", pred, fmt::join(args, ", "));
}

Atom Atom::Positive() const { return {pred, args, false}; }

bool Atom::operator<(const Atom& o) const {
  return std::tie(pred, args, negated) < std::tie(o.pred, o.args, o.negated);
}

bool Atom::operator==(const Atom& o) const {
  return pred == o.pred && args == o.args && negated == o.negated;
}

std::optional<Atom> ParseAtom(const std::string& input) {
  std::string text = Trim(input);
  Atom atom;
  if (text.rfind("not ", 0) == 0) {
    atom.negated = true;
    text = Trim(text.substr(4));
  }
  const size_t open = text.find('(');
  if (open == std::string::npos || text.back() != ')') return std::nullopt;
  atom.pred = Trim(text.substr(0, open));
  if (!IsName(atom.pred)) return std::nullopt;
  const std::string inner = text.substr(open + 1, text.size() - open - 2);
  if (inner.find_first_of("()") != std::string::npos) return std::nullopt;
  if (!Trim(inner).empty()) {
    size_t start = 0;
    while (true) {
      size_t comma = inner.find(',', start);
      std::string arg = Trim(inner.substr(start, comma - start));
      if (!IsName(arg)) return std::nullopt;
      atom.args.push_back(arg);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return atom;
}

std::vector<Atom> ParseAtoms(const std::vector<std::string>& texts, const std::string& where) {
  std::vector<Atom> out;
  for (const auto& t : texts) {
    auto atom = ParseAtom(t);
    if (!atom) {
      throw InputError(fmt::format("{}: '{}' is not a fact of the form pred(arg, ...)", where, t));
    }
    out.push_back(*atom);
  }
  return out;
}

std::vector<std::string> Texts(const std::vector<Atom>& atoms) {
  std::vector<std::string> out;
  for (const auto& a : atoms) out.push_back(a.Text());
  return out;
}

Atom Bind(const Atom& atom, const std::map<std::string, std::string>& binding) {
  Atom out = atom;
  for (auto& arg : out.args) {
    auto it = binding.find(arg);
    if (it != binding.end()) arg = it->second;
  }
  return out;
}

std::vector<Atom> FactSet::Match(const std::string& pred,
                                 const std::vector<std::string>& args) const {
  std::vector<Atom> out;
  for (auto it = facts_.lower_bound(Atom{pred, {}, false});
       it != facts_.end() && it->pred == pred; ++it) {
    if (it->args.size() != args.size()) continue;
    bool ok = true;
    for (size_t i = 0; i < args.size() && ok; ++i) ok = args[i] == "*" || args[i] == it->args[i];
    if (ok) out.push_back(*it);
  }
  return out;
}

}  // namespace replan::reasoner
