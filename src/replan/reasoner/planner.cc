#include "replan/reasoner/planner.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <functional>
#include <set>
#include <sstream>

#include "replan/common/error.h"

namespace replan::reasoner {

namespace {

constexpr int kMaxDepth = 8;        // steps in one plan
constexpr size_t kMaxNodes = 20000; // states the search may visit

// Operators that carry an object: what they hold open matters.
bool Carries(const std::string& op) {
  return op == "put_inside" || op == "put_on_container" || op == "put_on" || op == "press" ||
         op == "take_out";
}

std::vector<std::string> Tokens(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

std::string Trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\n.");
  size_t e = s.find_last_not_of(" \t\n.");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

double SymbolicPlanner::Number(const FactSet& state, const std::string& pred,
                               const std::string& name, double fallback) const {
  auto facts = state.Match(pred, {name, "*"});
  if (facts.empty()) return fallback;
  try {
    return std::stod(facts.front().args[1]);
  } catch (const std::exception&) {
    return fallback;
  }
}

bool SymbolicPlanner::Holds(const Atom& atom, const FactSet& state) const {
  const bool value = [&] {
    const auto& a = atom.args;
    const std::string& p = atom.pred;
    if (p == "open" && a.size() == 1 && catalogue_.Find(a[0])) {
      const auto arts = catalogue_.ArticulationsOf(a[0]);
      return std::any_of(arts.begin(), arts.end(),
                         [&](const ArticulationInfo* x) { return state.Has({"open", {x->name}}); });
    }
    if (p == "blocked" && a.size() == 1) return !state.Match("blocks", {"*", a[0]}).empty();
    if (p == "closed_container" && a.size() == 1) {
      if (!catalogue_.Affords(a[0], "container")) return false;
      const auto arts = catalogue_.ArticulationsOf(a[0]);
      return !arts.empty() &&
             std::none_of(arts.begin(), arts.end(), [&](const ArticulationInfo* x) {
               return state.Has({"open", {x->name}});
             });
    }
    if (p == "accessible" && a.size() == 1) {
      for (const auto& f : state.Match("inside", {a[0], "*"})) {
        if (Holds({"closed_container", {f.args[1]}}, state)) return false;
      }
      // Believed behind a door that is not open yet.
      for (const auto& f : state.Match("behind", {a[0], "*"})) {
        if (!state.Has({"open", {f.args[1]}})) return false;
      }
      return true;
    }
    if (p == "full" && a.size() == 1) {
      const int capacity = catalogue_.Capacity(a[0]);
      if (capacity <= 0) return false;
      std::set<std::string> held;
      for (const auto& f : state.Match("inside", {"*", a[0]})) held.insert(f.args[0]);
      for (const auto& f : state.Match("on", {"*", a[0]})) held.insert(f.args[0]);
      return static_cast<int>(held.size()) >= capacity;
    }
    if (p == "visible" && a.size() == 1) {
      if (state.Has(atom.Positive())) return true;
      // An object believed behind a door comes into view when that door is open.
      if (!state.Has({"assumed", {a[0]}})) return false;
      for (const auto& f : state.Match("behind", {a[0], "*"})) {
        if (state.Has({"open", {f.args[1]}})) return true;
      }
      return false;
    }
    if (std::find(a.begin(), a.end(), "*") != a.end()) return !state.Match(p, a).empty();
    return state.Has(atom.Positive());
  }();
  return value != atom.negated;
}

bool SymbolicPlanner::GoalHolds(const Atom& atom, const FactSet& state) const {
  if (atom.pred == "on" && atom.args.size() == 2) {
    const bool on = state.Has({"on", atom.args}) || state.Has({"inside", atom.args});
    return on != atom.negated;
  }
  return Holds(atom, state);
}

bool SymbolicPlanner::Satisfied(const Goal& goal, const FactSet& state) const {
  return std::all_of(goal.atoms.begin(), goal.atoms.end(),
                     [&](const Atom& a) { return GoalHolds(a, state); });
}

bool SymbolicPlanner::Applicable(const Step& step, const FactSet& state) const {
  return std::all_of(step.op->pre.begin(), step.op->pre.end(),
                     [&](const Atom& a) { return Holds(Bind(a, step.binding), state); });
}

FactSet SymbolicPlanner::Apply(const Step& step, const FactSet& state) const {
  FactSet next = state;
  for (const Atom& a : step.op->del) {
    Atom bound = Bind(a, step.binding);
    for (const auto& f : next.Match(bound.pred, bound.args)) next.Remove(f);
  }
  for (const Atom& a : step.op->add) {
    Atom bound = Bind(a, step.binding);
    // An object put somewhere is nowhere else, and no longer in anything's way.
    if ((bound.pred == "inside" || bound.pred == "on") && bound.args.size() == 2) {
      for (const char* rel : {"inside", "on", "blocks", "away"}) {
        for (const auto& f : next.Match(rel, {bound.args[0], "*"})) next.Remove(f);
      }
      for (const auto& f : next.Match("behind", {bound.args[0], "*"})) next.Remove(f);
      next.Remove({"assumed", {bound.args[0]}});
      next.Add({"visible", {bound.args[0]}});
    }
    next.Add(bound);
  }
  if (step.op->name == "remove_blocker" || step.op->name == "take_out") {
    next.Remove({"assumed", {step.binding.at("x")}});
  }
  if (!step.op->unlock.empty()) {
    const std::string by = step.binding.at(step.op->unlock);
    for (const auto& f : next.Match("may_unlock", {by, "*"})) next.Remove({"locked", {f.args[1]}});
  }
  return next;
}

std::vector<Step> SymbolicPlanner::Instances(const Operator& op) const {
  std::vector<Step> out;
  Step step;
  step.op = &op;
  std::function<void(size_t)> bind = [&](size_t i) {
    if (i == op.params.size()) {
      out.push_back(step);
      return;
    }
    const auto& [var, type] = op.params[i];
    for (const auto& name : catalogue_.OfType(type)) {
      bool repeated = std::any_of(step.binding.begin(), step.binding.end(),
                                  [&](const auto& b) { return b.second == name; });
      if (repeated) continue;
      step.binding[var] = name;
      bind(i + 1);
      step.binding.erase(var);
    }
  };
  bind(0);
  return out;
}

std::vector<Step> SymbolicPlanner::Search(const FactSet& start, const Goal& goal) const {
  if (Satisfied(goal, start)) return {};
  std::vector<Step> all;
  for (const auto& op : catalogue_.kb().operators) {
    auto inst = Instances(op);
    all.insert(all.end(), inst.begin(), inst.end());
  }
  struct Node {
    FactSet state;
    int parent;
    int step;  // index into all
    int depth;
  };
  std::vector<Node> nodes = {{start, -1, -1, 0}};
  std::set<FactSet> seen = {start};
  std::deque<int> queue = {0};
  while (!queue.empty() && nodes.size() < kMaxNodes) {
    const int at = queue.front();
    queue.pop_front();
    if (nodes[at].depth >= kMaxDepth) continue;
    for (size_t s = 0; s < all.size(); ++s) {
      if (!Applicable(all[s], nodes[at].state)) continue;
      FactSet next = Apply(all[s], nodes[at].state);
      if (!seen.insert(next).second) continue;
      nodes.push_back({std::move(next), at, static_cast<int>(s), nodes[at].depth + 1});
      const int id = static_cast<int>(nodes.size()) - 1;
      if (Satisfied(goal, nodes[id].state)) {
        std::vector<Step> plan;
        for (int n = id; nodes[n].parent >= 0; n = nodes[n].parent) plan.push_back(all[nodes[n].step]);
        std::reverse(plan.begin(), plan.end());
        return plan;
      }
      queue.push_back(id);
    }
  }
  return {};
}

std::optional<Step> SymbolicPlanner::StepFor(const Atom& atom) const {
  for (const auto& op : catalogue_.kb().operators) {
    const auto& effects = atom.negated ? op.del : op.add;
    for (const Atom& e : effects) {
      if (e.pred != atom.pred || e.args.size() != atom.args.size()) continue;
      Step step;
      step.op = &op;
      bool ok = true;
      for (size_t i = 0; i < e.args.size() && ok; ++i) step.binding[e.args[i]] = atom.args[i];
      for (const auto& [var, type] : op.params) {
        auto it = step.binding.find(var);
        ok = ok && it != step.binding.end() && catalogue_.Is(it->second, type);
      }
      if (ok) return step;
    }
  }
  // open(object): open its first articulation.
  if (atom.pred == "open" && !atom.negated && atom.args.size() == 1) {
    const auto arts = catalogue_.ArticulationsOf(atom.args[0]);
    if (!arts.empty()) return StepFor({"open", {arts.front()->name}});
  }
  return std::nullopt;
}

std::string SymbolicPlanner::Write(Step step, const FactSet& state) const {
  std::string text = step.op->subtask;
  for (const auto& [var, name] : step.binding) {
    const std::string slot = "{" + var + "}";
    for (size_t at; (at = text.find(slot)) != std::string::npos;) text.replace(at, slot.size(), name);
  }
  if (Carries(step.op->name) && step.holds.empty()) {
    std::set<std::string> containers;
    for (const auto& f : state.Match("inside", {step.binding.at("x"), "*"})) containers.insert(f.args[1]);
    for (const char* v : {"c", "s"}) {
      auto it = step.binding.find(v);
      if (it != step.binding.end() && catalogue_.Affords(it->second, "container")) containers.insert(it->second);
    }
    for (const auto& c : containers) {
      for (const ArticulationInfo* a : catalogue_.ArticulationsOf(c)) {
        if (state.Has({"open", {a->name}})) step.holds.push_back(a->name);
      }
    }
    // The door it was believed behind, now open.
    for (const auto& f : state.Match("behind", {step.binding.at("x"), "*"})) {
      const std::string& a = f.args[1];
      if (state.Has({"open", {a}}) &&
          std::find(step.holds.begin(), step.holds.end(), a) == step.holds.end()) {
        step.holds.push_back(a);
      }
    }
  }
  if (!step.distance_m) {
    if (step.op->name == "remove_blocker") {
      // A long object in the way has to clear it along its whole length.
      const double extent = Number(state, "extent", step.binding.at("x"), 0);
      if (extent >= 0.25) step.distance_m = extent + 0.05;
    } else if (step.op->name == "take_out") {
      const double size = Number(state, "extent", step.binding.at("c"), 0.1);
      step.distance_m = std::clamp(size + 0.15, 0.2, 0.5);
    }
  }
  if (!step.holds.empty()) text += fmt::format(", keeping {} open", fmt::join(step.holds, " and "));
  if (step.distance_m) text += fmt::format(", at least {:.2f} m away", *step.distance_m);
  return text;
}

std::optional<Step> SymbolicPlanner::Read(const std::string& subtask) const {
  std::string text = Trim(subtask);
  Step step;
  // Trailing clauses: ", keeping A and B open", ", at least 0.45 m away".
  while (true) {
    const size_t comma = text.rfind(", ");
    if (comma == std::string::npos) break;
    const std::string clause = text.substr(comma + 2);
    auto words = Tokens(clause);
    if (words.size() >= 3 && words.front() == "keeping" && words.back() == "open") {
      for (size_t i = 1; i + 1 < words.size(); ++i) {
        if (words[i] != "and") step.holds.push_back(words[i]);
      }
    } else if (words.size() == 5 && words[0] == "at" && words[1] == "least" && words[3] == "m" &&
               words[4] == "away") {
      try {
        step.distance_m = std::stod(words[2]);
      } catch (const std::exception&) {
        return std::nullopt;
      }
    } else {
      break;
    }
    text = Trim(text.substr(0, comma));
  }
  const auto tokens = Tokens(text);
  for (const auto& op : catalogue_.kb().operators) {
    const auto pattern = Tokens(op.subtask);
    if (pattern.size() != tokens.size()) continue;
    std::map<std::string, std::string> binding;
    bool ok = true;
    for (size_t i = 0; i < pattern.size() && ok; ++i) {
      const std::string& p = pattern[i];
      if (p.size() > 2 && p.front() == '{' && p.back() == '}') {
        binding[p.substr(1, p.size() - 2)] = tokens[i];
      } else {
        ok = p == tokens[i];
      }
    }
    for (const auto& [var, type] : op.params) {
      ok = ok && binding.count(var) && catalogue_.Is(binding[var], type);
    }
    if (!ok) continue;
    step.op = &op;
    step.binding = std::move(binding);
    return step;
  }
  return std::nullopt;
}

Sizes SymbolicPlanner::SizesOf(const FactSet& state) {
  Sizes sizes;
  for (const auto& f : state.Match("extent", {"*", "*"})) {
    try {
      sizes[f.args[0]] = std::stod(f.args[1]);
    } catch (const std::exception&) {
    }
  }
  return sizes;
}

Goal SymbolicPlanner::GoalOf(const std::string& task, const Sizes* sizes) const {
  if (auto step = Read(task)) {
    Goal goal;
    for (const Atom& a : step->op->add) goal.atoms.push_back(Bind(a, step->binding));
    for (const Atom& a : step->op->del) {
      Atom n = Bind(a, step->binding);
      n.negated = true;
      if (n.pred != "on") goal.atoms.push_back(n);
    }
    if (!step->op->unlock.empty() && goal.atoms.empty()) {
      goal.atoms.push_back({"actuated", {step->binding.at(step->op->unlock)}});
    }
    return goal;
  }
  return parser_.Parse(task, sizes);
}

void SymbolicPlanner::ApplyDiagnosis(const Diagnosis& diagnosis, FactSet& state) const {
  for (const auto& answer : diagnosis.answers) {
    for (const auto& text : answer.facts) {
      auto fact = ParseAtom(text);
      if (!fact || fact->negated) continue;
      const auto& a = fact->args;
      // A fresh look overrides what was believed about the same things.
      if ((fact->pred == "open" || fact->pred == "closed" || fact->pred == "ajar") && a.size() == 1) {
        for (const char* s : {"open", "closed", "ajar"}) state.Remove({s, {a[0]}});
      } else if (fact->pred == "nothing_blocks" && a.size() == 1) {
        for (const auto& f : state.Match("blocks", {"*", a[0]})) state.Remove(f);
      } else if ((fact->pred == "inside" || fact->pred == "on") && a.size() == 2) {
        for (const char* rel : {"inside", "on"}) {
          for (const auto& f : state.Match(rel, {a[0], "*"})) state.Remove(f);
        }
        state.Remove({"assumed", {a[0]}});
      } else if ((fact->pred == "extent" || fact->pred == "range") && a.size() == 2) {
        for (const auto& f : state.Match(fact->pred, {a[0], "*"})) state.Remove(f);
      } else if (fact->pred == "hidden" && a.size() == 1) {
        state.Remove({"visible", {a[0]}});
      } else if (fact->pred == "visible" && a.size() == 1) {
        state.Remove({"assumed", {a[0]}});
      }
      state.Add(*fact);
    }
  }
}

void SymbolicPlanner::ApplyHypotheses(const Step& failed, FactSet& state) const {
  // Forward chaining over the rules of failures.yaml until nothing new is believed.
  for (int round = 0; round < 4; ++round) {
    bool changed = false;
    for (const Hypothesis& h : catalogue_.kb().hypotheses) {
      if (h.failed != failed.op->name) continue;
      std::function<void(size_t, std::map<std::string, std::string>)> match =
          [&](size_t i, std::map<std::string, std::string> binding) {
            if (i == h.conditions.size()) {
              for (const Atom& t : h.then) {
                Atom fact = Bind(t, binding);
                if (!state.Has(fact)) {
                  state.Add(fact);
                  changed = true;
                }
              }
              return;
            }
            Atom c = Bind(h.conditions[i], binding);
            std::vector<size_t> free;
            for (size_t k = 0; k < c.args.size(); ++k) {
              if (c.args[k].size() == 1 && std::islower(static_cast<unsigned char>(c.args[k][0]))) {
                free.push_back(k);
              }
            }
            if (free.empty()) {
              if (Holds(c, state)) match(i + 1, binding);
              return;
            }
            if (c.negated) return;  // a negated condition must be ground
            std::vector<std::string> pattern = c.args;
            for (size_t k : free) pattern[k].assign(1, '*');
            for (const auto& f : state.Match(c.pred, pattern)) {
              auto next = binding;
              for (size_t k : free) next[c.args[k]] = f.args[k];
              match(i + 1, next);
            }
          };
      match(0, failed.binding);
    }
    if (!changed) break;
  }
}

void SymbolicPlanner::AssumeHiddenObjects(FactSet& state) const {
  for (const auto& o : catalogue_.objects()) {
    if (!o.movable || Holds({"visible", {o.name}}, state)) continue;
    if (!state.Match("inside", {o.name, "*"}).empty()) continue;  // seen in something earlier
    // The nearest container with a door neither open nor believed locked, and that door.
    std::string best, door;
    double best_range = 1e9;
    for (const auto& c : catalogue_.objects()) {
      if (c.name == o.name || !catalogue_.Affords(c.name, "container")) continue;
      const double range = Number(state, "range", c.name, 1e6);
      if (range >= best_range) continue;
      for (const ArticulationInfo* a : catalogue_.ArticulationsOf(c.name)) {
        if (state.Has({"open", {a->name}}) || state.Has({"locked", {a->name}})) continue;
        best = c.name;
        door = a->name;
        best_range = range;
        break;
      }
    }
    for (const auto& f : state.Match("behind", {o.name, "*"})) state.Remove(f);
    state.Remove({"assumed", {o.name}});
    if (best.empty()) continue;
    // Behind the door, not "inside": where it is exactly is not known, and a goal of putting it
    // into that container must not look done.
    state.Add({"behind", {o.name, door}});
    state.Add({"assumed", {o.name}});
  }
}

FactSet SymbolicPlanner::StateFrom(const Knowledge& knowledge) const {
  FactSet state;
  if (knowledge.seen_objects.empty() && knowledge.scene_facts.empty()) {
    // No perception: the object list is all there is. Doors are taken as closed, and no
    // movable object is known to be in sight: each is looked for like an unseen one.
    for (const auto& o : catalogue_.objects()) {
      if (!o.movable) state.Add({"visible", {o.name}});
    }
    for (const auto& a : catalogue_.articulations()) state.Add({"closed", {a.name}});
  } else {
    for (const auto& text : knowledge.scene_facts) {
      if (auto fact = ParseAtom(text); fact && !fact->negated) state.Add(*fact);
    }
    for (const auto& name : knowledge.seen_objects) state.Add({"visible", {name}});
  }
  // Attempts and diagnoses in the order they happened.
  size_t next_diagnosis = 0;
  auto diagnose_until = [&](size_t attempts) {
    while (next_diagnosis < knowledge.diagnoses.size() &&
           static_cast<size_t>(knowledge.diagnoses[next_diagnosis].after_attempts) <= attempts) {
      const Diagnosis& d = knowledge.diagnoses[next_diagnosis++];
      ApplyDiagnosis(d, state);
      if (auto failed = Read(d.subtask)) ApplyHypotheses(*failed, state);
    }
  };
  for (size_t i = 0; i < knowledge.attempts.size(); ++i) {
    diagnose_until(i);
    const Attempt& a = knowledge.attempts[i];
    if (!a.success) continue;
    if (auto step = Read(a.subtask)) state = Apply(*step, state);
  }
  diagnose_until(knowledge.attempts.size());
  AssumeHiddenObjects(state);
  return state;
}

}  // namespace replan::reasoner
