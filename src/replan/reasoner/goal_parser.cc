#include "replan/reasoner/goal_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "replan/common/error.h"
#include "replan/common/strings.h"

namespace replan::reasoner {

namespace {

using WordList = std::vector<std::string>;

// Position of phrase `p` in `w` at or after `from`, or npos.
size_t FindPhrase(const WordList& w, const WordList& p, size_t from = 0) {
  if (p.empty() || p.size() > w.size()) return std::string::npos;
  for (size_t i = from; i + p.size() <= w.size(); ++i) {
    if (std::equal(p.begin(), p.end(), w.begin() + i)) return i;
  }
  return std::string::npos;
}

WordList Slice(const WordList& w, size_t b, size_t e) {
  return WordList(w.begin() + std::min(b, w.size()), w.begin() + std::min(e, w.size()));
}

std::string Joined(const WordList& w) { return fmt::format("{}", fmt::join(w, " ")); }

}  // namespace

std::string Goal::Text() const {
  std::vector<std::string> parts;
  for (const auto& a : atoms) parts.push_back(a.Text());
  return fmt::format("{}", fmt::join(parts, " and "));
}

bool GoalParser::Fits(const std::string& word, const std::string& name) const {
  const KnowledgeBase& kb = catalogue_.kb();
  const std::string object = catalogue_.ObjectOf(name);
  const ObjectEntry* o = catalogue_.Find(object);
  if (!o) return false;
  auto in = [&](const WordList& list) {
    return std::find(list.begin(), list.end(), word) != list.end();
  };
  if (in(Words(object)) || in(Words(o->colour)) || in(Words(o->category))) return true;
  const std::string category = catalogue_.CategoryOf(object);
  // A description's adjectives describe the object ("wooden", "sliding"); the nouns of other
  // kinds of things in it ("room for one cube") do not name it.
  if (in(Words(o->description)) && (kb.CategoryOf(word).empty() || kb.CategoryOf(word) == category)) {
    return true;
  }
  if (!category.empty()) {
    if (kb.CategoryOf(word) == category) return true;
    if (const Category* c = kb.FindCategory(category)) {
      for (const auto& s : c->synonyms) {
        if (in(Words(s))) return true;
      }
      if (std::find(c->similar.begin(), c->similar.end(), word) != c->similar.end()) return true;
    }
  }
  // A part or articulation also fits its own words ("left", "door", "handle").
  if (name != object && in(Words(name.substr(object.size() + 1)))) return true;
  // Size words are judged by the planner's eyes, not the catalogue: they fit anything.
  return kb.small_words.count(word) || kb.large_words.count(word);
}

std::vector<std::string> GoalParser::Candidates(const WordList& words, std::string* why) const {
  std::vector<std::string> names;
  for (const auto& o : catalogue_.objects()) {
    names.push_back(o.name);
    for (const auto& j : o.joints) names.push_back(j);
  }
  const KnowledgeBase& kb = catalogue_.kb();
  std::vector<std::pair<int, std::string>> scored;
  for (const auto& name : names) {
    int score = 0;
    bool all = true;
    const std::string object = catalogue_.ObjectOf(name);
    // An articulation's own words, less those its object's name has ("red_lever_lever").
    WordList local = name == object ? WordList{} : Words(name.substr(object.size() + 1));
    const WordList object_words = Words(object);
    local.erase(std::remove_if(local.begin(), local.end(),
                               [&](const std::string& w) {
                                 return std::find(object_words.begin(), object_words.end(), w) !=
                                        object_words.end();
                               }),
                local.end());
    bool local_named = false;
    for (const auto& w : words) {
      if (!Fits(w, name)) {
        all = false;
        break;
      }
      if (std::find(local.begin(), local.end(), w) != local.end()) local_named = true;
      const WordList name_words = Words(object);
      score += std::find(name_words.begin(), name_words.end(), w) != name_words.end() ? 2 : 1;
    }
    if (!all) continue;
    // An articulation is meant only when the phrase names its own words ("the left door").
    if (name != object && !local_named) continue;
    if (name != object) score += 1;
    scored.emplace_back(score, name);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::string> out;
  for (const auto& [score, name] : scored) out.push_back(name);
  if (out.empty() && why) {
    std::vector<std::string> unknown;
    for (const auto& w : words) {
      bool any = std::any_of(names.begin(), names.end(), [&](const auto& n) { return Fits(w, n); });
      if (!any && !kb.colours.count(w)) unknown.push_back(w);
    }
    *why = unknown.empty()
               ? fmt::format("no object is '{}'", Joined(words))
               : fmt::format("the words '{}' fit no object", Joined(unknown));
  }
  // Keep only the best-scoring ones: a unique best wins.
  if (scored.size() > 1 && scored[0].first > scored[1].first) return {out.front()};
  return out;
}

std::string GoalParser::Ground(const WordList& input, std::string* why, const Sizes* sizes) const {
  const KnowledgeBase& kb = catalogue_.kb();
  WordList words;
  for (const auto& w : input) {
    if (!kb.ignore.count(w)) words.push_back(w);
  }
  if (words.empty()) {
    if (why) *why = "an empty noun phrase";
    return "";
  }
  // Relative colour references: "<head> with the same colour as <reference>".
  struct Relation {
    const std::vector<std::string>* phrases;
    bool same;
  };
  for (const Relation& rel : {Relation{&kb.different_colour, false}, Relation{&kb.same_colour, true}}) {
    for (const auto& phrase : *rel.phrases) {
      WordList p = Words(phrase);
      WordList raw = input;
      size_t at = FindPhrase(raw, p);
      if (at == std::string::npos) continue;
      std::string sub_why;
      std::string reference = Ground(Slice(raw, at + p.size(), raw.size()), &sub_why);
      if (reference.empty()) {
        if (why) *why = "in '" + Joined(raw) + "': " + sub_why;
        return "";
      }
      const ObjectEntry* ref = catalogue_.Find(catalogue_.ObjectOf(reference));
      WordList head;
      for (const auto& w : Slice(raw, 0, at)) {
        if (!kb.ignore.count(w)) head.push_back(w);
      }
      std::vector<std::string> matches;
      for (const auto& c : Candidates(head, why)) {
        const ObjectEntry* o = catalogue_.Find(catalogue_.ObjectOf(c));
        if (!o || o->name == ref->name) continue;
        if ((o->colour == ref->colour) == rel.same) matches.push_back(c);
      }
      if (matches.size() == 1) return matches.front();
      if (why) {
        *why = matches.empty()
                   ? fmt::format("no {} has {} colour as {} ({})", Joined(head),
                                 rel.same ? "the same" : "a different", ref->name, ref->colour)
                   : fmt::format("'{}' could be {}", Joined(input), fmt::join(matches, " or "));
      }
      return "";
    }
  }
  // "the cube that is not red": drop the colour and filter.
  for (const auto& phrase : kb.not_colour) {
    WordList p = Words(phrase);
    size_t at = FindPhrase(input, p);
    if (at == std::string::npos || at + p.size() >= input.size()) continue;
    const std::string colour = input[at + p.size()];
    if (!kb.colours.count(colour)) continue;
    WordList head;
    for (const auto& w : Slice(input, 0, at)) {
      if (!kb.ignore.count(w)) head.push_back(w);
    }
    for (const auto& w : Slice(input, at + p.size() + 1, input.size())) {
      if (!kb.ignore.count(w)) head.push_back(w);
    }
    std::vector<std::string> matches;
    for (const auto& c : Candidates(head, why)) {
      const ObjectEntry* o = catalogue_.Find(catalogue_.ObjectOf(c));
      if (o && o->colour != colour) matches.push_back(c);
    }
    if (matches.size() == 1) return matches.front();
    if (why) *why = fmt::format("{} object(s) are {} but not {}", matches.size(), Joined(head), colour);
    return "";
  }
  std::vector<std::string> matches = Candidates(words, why);
  if (matches.size() == 1) return matches.front();
  // "the small cabinet": the smallest of those that fit, when the eyes measured them all and it
  // is clearly (10 %) the smallest; likewise the largest.
  const bool small = std::any_of(words.begin(), words.end(), [&](const auto& w) { return kb.small_words.count(w) > 0; });
  const bool large = std::any_of(words.begin(), words.end(), [&](const auto& w) { return kb.large_words.count(w) > 0; });
  if (matches.size() > 1 && sizes && small != large) {
    std::vector<std::pair<double, std::string>> measured;
    for (const auto& m : matches) {
      auto it = sizes->find(catalogue_.ObjectOf(m));
      if (it != sizes->end()) measured.emplace_back(small ? it->second : -it->second, m);
    }
    std::sort(measured.begin(), measured.end());
    if (measured.size() == matches.size()) {
      const double best = std::abs(measured[0].first), next = std::abs(measured[1].first);
      if (small ? next > 1.1 * best : best > 1.1 * next) return measured.front().second;
    }
  }
  if (matches.size() > 1 && why) {
    *why = fmt::format("'{}' could be {}", Joined(words), fmt::join(matches, " or "));
  }
  return "";
}

Goal GoalParser::Parse(const std::string& instruction, const Sizes* sizes) const {
  const KnowledgeBase& kb = catalogue_.kb();
  WordList words = Words(instruction);
  // Leading politeness: "please", "could you".
  size_t start = 0;
  while (start < words.size() && kb.ignore.count(words[start])) ++start;
  words = Slice(words, start, words.size());
  std::vector<std::string> verbs, names;
  for (const auto& o : catalogue_.objects()) names.push_back(o.name);
  std::string best_why;
  for (const GoalForm& form : kb.goals) {
    for (const auto& verb : form.verbs) {
      WordList v = Words(verb);
      verbs.push_back(verb);
      if (FindPhrase(words, v) != 0) continue;
      const WordList rest = Slice(words, v.size(), words.size());
      if (form.joins.empty()) {
        std::string why;
        std::string name = Ground(rest, &why, sizes);
        if (name.empty()) {
          if (best_why.empty()) best_why = why;
          continue;
        }
        auto atom = ParseAtom(fmt::format(fmt::runtime(form.goal), name));
        return Goal{{*atom}};
      }
      // The last join that splits the rest into two groundable phrases.
      for (size_t pos = rest.size(); pos-- > 0;) {
        for (const auto& join : form.joins) {
          WordList j = Words(join);
          if (FindPhrase(rest, j, pos) != pos) continue;
          std::string why_a, why_b;
          std::string a = Ground(Slice(rest, 0, pos), &why_a, sizes);
          std::string b = Ground(Slice(rest, pos + j.size(), rest.size()), &why_b, sizes);
          if (!a.empty() && !b.empty()) {
            auto atom = ParseAtom(fmt::format(fmt::runtime(form.goal), a, b));
            return Goal{{*atom}};
          }
          if (best_why.empty()) best_why = !why_a.empty() ? why_a : why_b;
        }
      }
    }
  }
  std::sort(verbs.begin(), verbs.end());
  verbs.erase(std::unique(verbs.begin(), verbs.end()), verbs.end());
  std::string closest;
  if (!words.empty()) {
    std::string joined;
    for (const auto& w : words) joined += (joined.empty() ? "" : "_") + w;
    closest = fmt::format("; closest names: {}", JoinNames(ClosestNames(joined, names)));
  }
  throw InputError(fmt::format(
      "cannot understand the instruction '{}'{}; it should start with one of the verbs {} and "
      "name objects of the scene ({}){}",
      instruction, best_why.empty() ? "" : " (" + best_why + ")", JoinNames(verbs),
      JoinNames(names), closest));
}

}  // namespace replan::reasoner
