// The offline high-level planner's core: a symbolic state built from what was perceived and
// done, operators from operators.yaml, and a breadth-first forward search from the state to
// the goal. Subtasks are written (and read back) in the operators' own phrasing.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "replan/agent/roles.h"
#include "replan/reasoner/catalogue.h"
#include "replan/reasoner/facts.h"
#include "replan/reasoner/goal_parser.h"

namespace replan::reasoner {

// An operator applied to names, with what its subtask text adds.
struct Step {
  const Operator* op = nullptr;
  std::map<std::string, std::string> binding;  // variable -> catalogue name
  std::vector<std::string> holds;              // articulations kept open meanwhile
  std::optional<double> distance_m;            // how far to push, when said
};

class SymbolicPlanner {
 public:
  // Both must outlive the planner.
  SymbolicPlanner(const Catalogue& catalogue, const GoalParser& parser)
      : catalogue_(catalogue), parser_(parser) {}

  // What `knowledge` implies: the first perception (or, without one, every articulation closed
  // and no movable object known to be in sight), then in order of time each successful attempt's effects and
  // each diagnosis' facts with the hypotheses they support; last, every unseen object is
  // assumed in the nearest closed container that is not believed locked.
  FactSet StateFrom(const Knowledge& knowledge) const;
  // The goal `task` asks for: a subtask in the operators' phrasing means that step's effects;
  // anything else is an instruction for the goal parser (which throws InputError).
  // `sizes` (may be null): perceived sizes for size words (SizesOf).
  Goal GoalOf(const std::string& task, const Sizes* sizes = nullptr) const;
  // The shortest sequence of steps from `state` to `goal`; empty when none is found within
  // the search's bounds (or the goal already holds).
  std::vector<Step> Search(const FactSet& state, const Goal& goal) const;

  // The extent(x, metres) facts of `state`.
  static Sizes SizesOf(const FactSet& state);
  // Whether a fact holds in `state`, with the derived predicates (operators.yaml).
  bool Holds(const Atom& atom, const FactSet& state) const;
  // Whether a goal atom holds: as Holds, but on(x, s) is met by x inside s too.
  bool GoalHolds(const Atom& atom, const FactSet& state) const;
  bool Satisfied(const Goal& goal, const FactSet& state) const;
  // Whether every precondition of `step` holds in `state`.
  bool Applicable(const Step& step, const FactSet& state) const;
  // The state after `step`.
  FactSet Apply(const Step& step, const FactSet& state) const;

  // The subtask text of `step` taken in `state`: its phrase, the articulations held open when
  // it carries an object out of or into an open container, how far to push when that matters.
  std::string Write(Step step, const FactSet& state) const;
  // A subtask text read back; nullopt when it is not in an operator's phrasing.
  std::optional<Step> Read(const std::string& subtask) const;
  // The step that achieves `atom` (an operator whose effects contain it), or nullopt.
  std::optional<Step> StepFor(const Atom& atom) const;

 private:
  void ApplyDiagnosis(const Diagnosis& diagnosis, FactSet& state) const;
  void ApplyHypotheses(const Step& failed, FactSet& state) const;
  void AssumeHiddenObjects(FactSet& state) const;
  // Every binding of `op`'s parameters to names of their types.
  std::vector<Step> Instances(const Operator& op) const;
  double Number(const FactSet& state, const std::string& pred, const std::string& name,
                double fallback) const;

  const Catalogue& catalogue_;
  const GoalParser& parser_;
};

}  // namespace replan::reasoner
