// The four roles of the RePLan loop without any model: a symbolic planner over perceived facts,
// a perceiver over depth and segmentation answering with a consensus of perturbed views, a
// translator filling the operators' program templates, and rule-based checks. They are built
// from the scene's catalogue and the knowledge folder only, and see the world only through the
// Observations and motion reports the loop hands them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "replan/agent/roles.h"
#include "replan/agent/run_context.h"
#include "replan/reasoner/catalogue.h"
#include "replan/reasoner/goal_parser.h"
#include "replan/reasoner/knowledge.h"
#include "replan/reasoner/perception.h"
#include "replan/reasoner/planner.h"

namespace replan::reasoner {

// What the offline roles share: the knowledge, the catalogue and the perceiver's memory.
class Reasoner {
 public:
  Reasoner(std::vector<ObjectEntry> objects, KnowledgeBase kb);

  const KnowledgeBase& kb() const { return *kb_; }
  const Catalogue& catalogue() const { return *catalogue_; }
  const GoalParser& parser() const { return *parser_; }
  const SymbolicPlanner& planner() const { return *planner_; }
  Perception& perception() { return *perception_; }

  // The reward program for a subtask (an operator's phrasing, or any instruction the goal
  // parser reads as one step); "" with `why` set when there is none.
  std::string Program(const std::string& subtask, std::string* why) const;
  // The perceiver's answer to `question` in one view, with the facts it rests on.
  PerceiverAnswer AnswerInView(const std::string& question, const ViewGeometry& view);
  // Whether `goal` (an instruction) holds in one view; `why` says what does not. A statement the
  // view cannot judge counts as holding when `unjudged_holds`, else as not holding.
  bool GoalHoldsInView(const std::string& goal, const ViewGeometry& view, std::string* why,
                       bool unjudged_holds = true);

 private:
  std::unique_ptr<KnowledgeBase> kb_;
  std::unique_ptr<Catalogue> catalogue_;
  std::unique_ptr<GoalParser> parser_;
  std::unique_ptr<SymbolicPlanner> planner_;
  std::unique_ptr<Perception> perception_;
};

// Each role records one call per request in the run context (budget, counters) and a
// "role_call" trace event with backend "offline".
class OfflinePlanner : public HighLevelPlanner {
 public:
  OfflinePlanner(Reasoner& reasoner, RunContext& context) : r_(reasoner), context_(context) {}
  std::vector<std::string> Plan(const std::string& task, const Knowledge& knowledge) override;
  std::vector<std::string> WhyFailed(const std::string& subtask,
                                     const Knowledge& knowledge) override;

 private:
  Reasoner& r_;
  RunContext& context_;
};

class OfflinePerceiver : public Perceiver {
 public:
  // `variants`: K, the perturbed views each question is answered in.
  OfflinePerceiver(Reasoner& reasoner, RunContext& context, int variants = 6)
      : r_(reasoner), context_(context), variants_(variants) {}
  ObservationRequest Wants() const override { return {true, variants_, false}; }
  std::vector<std::string> ListObjects(const Observation& observation) override;
  std::vector<std::string> Facts(const Observation& observation) override;
  PerceiverAnswer Answer(const std::string& question, const Observation& observation,
                         const std::vector<ObjectEntry>& objects) override;

 private:
  Reasoner& r_;
  RunContext& context_;
  int variants_;
};

class OfflineTranslator : public Translator {
 public:
  OfflineTranslator(Reasoner& reasoner, RunContext& context) : r_(reasoner), context_(context) {}
  std::string Program(const TranslatorInput& input) override;

 private:
  Reasoner& r_;
  RunContext& context_;
};

class OfflineVerifier : public Verifier {
 public:
  OfflineVerifier(Reasoner& reasoner, RunContext& context) : r_(reasoner), context_(context) {}
  ObservationRequest Wants() const override { return {true, 0, false}; }
  Verdict CheckPlan(const std::string& task, const std::vector<std::string>& subtasks,
                    const Knowledge& knowledge) override;
  Verdict CheckProgram(const std::string& subtask, const std::string& program,
                       const Knowledge& knowledge) override;
  Verdict CheckDiagnosis(const Diagnosis& diagnosis,
                         const std::vector<ObjectEntry>& objects) override;
  Verdict ConfirmGoal(const std::string& goal, const Observation& observation) override;
  bool ConfirmsGoalEarly() const override { return true; }
  // As ConfirmGoal, but a goal statement the views cannot judge keeps the plan going.
  Verdict ConfirmGoalEarly(const std::string& goal, const Observation& observation) override;

 private:
  // Most views must show the goal; `early`: what no view can judge does not count as shown.
  Verdict CheckGoal(const std::string& goal, const Observation& observation, bool early);

  Reasoner& r_;
  RunContext& context_;
};

}  // namespace replan::reasoner
