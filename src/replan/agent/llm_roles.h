// The roles over a ChatModel: each fills a template from prompts/, asks for JSON with a schema and
// turns bad output into a bounded retry and then an empty / rejecting result (RoleContext).
#pragma once

#include <string>
#include <vector>

#include "replan/agent/prompt.h"
#include "replan/agent/role_call.h"
#include "replan/agent/roles.h"

namespace replan {

// prompts/planner.md (Plan) and prompts/planner_why_failed.md (WhyFailed).
class LlmPlanner : public HighLevelPlanner {
 public:
  explicit LlmPlanner(RoleContext& context);
  std::vector<std::string> Plan(const std::string& task, const Knowledge& knowledge) override;
  std::vector<std::string> WhyFailed(const std::string& subtask,
                                     const Knowledge& knowledge) override;

 private:
  RoleContext& context_;
  PromptTemplate plan_, why_failed_;
};

// prompts/perceiver_objects.md, perceiver_question.md (sent in `variants` wordings from
// perceiver_variants.md, concurrently) and perceiver_consensus.md.
class LlmPerceiver : public Perceiver {
 public:
  // `variants`: how many wordings to ask (at most the number in perceiver_variants.md).
  explicit LlmPerceiver(RoleContext& context, int variants = 6);
  // Colour only, and the view of where the last motion ended when there is one.
  ObservationRequest Wants() const override { return {false, 0, false, true}; }
  // Each sends observation.Png(), the nominal view's colour image.
  std::vector<std::string> ListObjects(const Observation& observation) override;
  // A model's first list may be wrong (the robot's own hand named as an object): list again.
  bool ListsAgainWhenDiagnosing() const override { return true; }
  // Each variant sends observation.Png() and, when the observation has it, the motion-end view.
  PerceiverAnswer Answer(const std::string& question, const Observation& observation,
                         const std::vector<ObjectEntry>& objects) override;
  // The wordings of `question` that are sent, in order.
  std::vector<std::string> Variants(const std::string& question) const;

 private:
  RoleContext& context_;
  int variants_;
  PromptTemplate objects_, question_, consensus_;
  std::vector<std::string> wordings_;  // each holds {{question}}
};

// prompts/translator.md, with docs/reward-api.md embedded.
class LlmTranslator : public Translator {
 public:
  // `api_doc`: the reward API text (empty: read docs/reward-api.md of the source tree).
  explicit LlmTranslator(RoleContext& context, std::string api_doc = "");
  // The model's program with names it wrote in its own words ("red bar") grounded to catalogue
  // names (GroundProgramNames over input.objects and input.valid_names); a "grounding" trace
  // event lists what was replaced.
  std::string Program(const TranslatorInput& input) override;

 private:
  RoleContext& context_;
  std::string api_doc_;
  PromptTemplate prompt_;
};

// prompts/verifier_plan.md, verifier_program.md, verifier_diagnosis.md, verifier_goal.md.
// CheckDiagnosis first rejects, without a model call, a diagnosis naming objects the scene does
// not have; the model may then call it consistent, inconclusive or rejected. A verifier whose
// model gives no usable answer accepts (and says so in the reason), so a broken verifier degrades
// to the no-verifier ablation instead of blocking the run; the early goal check is the exception
// (no usable answer keeps the plan going).
class LlmVerifier : public Verifier {
 public:
  explicit LlmVerifier(RoleContext& context);
  Verdict CheckPlan(const std::string& task, const std::vector<std::string>& subtasks,
                    const Knowledge& knowledge) override;
  Verdict CheckProgram(const std::string& subtask, const std::string& program,
                       const Knowledge& knowledge) override;
  Verdict CheckDiagnosis(const Diagnosis& diagnosis,
                         const std::vector<ObjectEntry>& objects) override;
  // Both send observation.Png().
  Verdict ConfirmGoal(const std::string& goal, const Observation& observation) override;
  bool ConfirmsGoalEarly() const override { return true; }
  Verdict ConfirmGoalEarly(const std::string& goal, const Observation& observation) override;

 private:
  // `accept_unanswered`: the verdict when the model gives no usable answer.
  Verdict Ask(const PromptTemplate& prompt, std::map<std::string, std::string> values,
              const std::string& png = "", bool accept_unanswered = true);

  RoleContext& context_;
  PromptTemplate plan_, program_, diagnosis_, goal_;
};

// The text of docs/reward-api.md in the source tree; throws InputError when unreadable.
std::string ReadRewardApiDoc();

}  // namespace replan
