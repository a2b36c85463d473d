// Plain C++ fakes of the four roles (roles.h) for tests of the loop: each answers from a script,
// records what it was asked (with the Knowledge it was given), and reserves and counts one
// request of the RunContext per call, as a real backend does (so run limits and the summary's
// role counters work as in a real run). No ChatModel anywhere.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "replan/agent/roles.h"
#include "replan/agent/run_context.h"

namespace replan::testing {

// Answers in order; the last one repeats; T{} when there are none.
template <typename T>
class Answers {
 public:
  Answers() = default;
  Answers(std::vector<T> answers) : answers_(std::move(answers)) {}  // NOLINT: implicit on purpose
  T Next() {
    if (answers_.empty()) return T{};
    const size_t i = std::min(next_, answers_.size() - 1);
    ++next_;
    return answers_[i];
  }

 private:
  std::vector<T> answers_;
  size_t next_ = 0;
};

// Answers by key (a task, a subtask, a question, a goal), each key with its own sequence, and a
// sequence for every key without one.
template <typename T>
class Script {
 public:
  void On(const std::string& key, std::vector<T> answers) { by_key_[key] = std::move(answers); }
  void Otherwise(std::vector<T> answers) { otherwise_ = std::move(answers); }
  T Next(const std::string& key) {
    auto it = by_key_.find(key);
    return it == by_key_.end() ? otherwise_.Next() : it->second.Next();
  }

 private:
  std::map<std::string, Answers<T>> by_key_;
  Answers<T> otherwise_;
};

// One call of a role: reserves a request (throws LoopStopped at the run's limit or after a stop,
// before the call counts) and adds it to the role's counters.
class FakeRole {
 public:
  FakeRole(RunContext& context, std::string role) : context_(context), role_(std::move(role)) {}
  // Requests this role made.
  int calls() const { return calls_; }

 protected:
  void CountCall() {
    context_.Reserve(1);
    RoleStats delta;
    delta.calls = 1;
    context_.Add(role_, delta);
    ++calls_;
  }

 private:
  RunContext& context_;
  std::string role_;
  int calls_ = 0;
};

// Plans and questions by task: plans.On("Open the cabinet", {{"Move the block", "Open ..."}}).
// A task without a script gets `plans.Otherwise(...)`, else an empty plan / no questions.
class FakePlanner : public HighLevelPlanner, public FakeRole {
 public:
  explicit FakePlanner(RunContext& context) : FakeRole(context, "planner") {}

  struct Asked {
    std::string task;      // the task planned, or the failed subtask asked about
    Knowledge knowledge;   // what the loop gave the planner then
  };

  std::vector<std::string> Plan(const std::string& task, const Knowledge& knowledge) override {
    CountCall();
    plan_calls.push_back({task, knowledge});
    return plans.Next(task);
  }
  std::vector<std::string> WhyFailed(const std::string& subtask,
                                     const Knowledge& knowledge) override {
    CountCall();
    why_failed_calls.push_back({subtask, knowledge});
    return questions.Next(subtask);
  }

  Script<std::vector<std::string>> plans;
  Script<std::vector<std::string>> questions;
  std::vector<Asked> plan_calls;
  std::vector<Asked> why_failed_calls;
};

// Lists `seen`, reports `facts` and answers by question (the answer's `question` is filled in).
class FakePerceiver : public Perceiver, public FakeRole {
 public:
  explicit FakePerceiver(RunContext& context) : FakeRole(context, "perceiver") {}

  ObservationRequest Wants() const override { return wants; }
  std::vector<std::string> ListObjects(const Observation&) override {
    CountCall();
    ++looks;
    return looks > 1 && !seen_later.empty() ? seen_later : seen;
  }
  bool ListsAgainWhenDiagnosing() const override { return lists_again; }
  std::vector<std::string> Facts(const Observation&) override {
    CountCall();
    return facts;
  }
  PerceiverAnswer Answer(const std::string& question, const Observation& observation,
                         const std::vector<ObjectEntry>&) override {
    CountCall();
    questions.push_back(question);
    answer_views.push_back(static_cast<int>(observation.views.size()));
    PerceiverAnswer a = answers.Next(question);
    if (a.question.empty()) a.question = question;
    return a;
  }

  ObservationRequest wants;
  std::vector<std::string> seen;
  std::vector<std::string> seen_later;  // listed from the second look on (empty: `seen`)
  bool lists_again = false;             // lists again at each diagnosis
  std::vector<std::string> facts;
  Script<PerceiverAnswer> answers;
  int looks = 0;                       // ListObjects calls
  std::vector<std::string> questions;  // asked, in order
  std::vector<int> answer_views;       // views in the observation of each Answer
};

// Program texts by subtask, taken as they are (no grounding); "" is "no usable answer".
class FakeTranslator : public Translator, public FakeRole {
 public:
  explicit FakeTranslator(RunContext& context) : FakeRole(context, "translator") {}

  std::string Program(const TranslatorInput& input) override {
    CountCall();
    inputs.push_back(input);
    return programs.Next(input.subtask);
  }

  Script<std::string> programs;
  std::vector<TranslatorInput> inputs;  // every input, in order
};

// Verdicts per check, by task / subtask / diagnosed subtask / goal; unscripted ones accept,
// except the early goal checks, which keep the plan going unless scripted.
class FakeVerifier : public Verifier, public FakeRole {
 public:
  explicit FakeVerifier(RunContext& context) : FakeRole(context, "verifier") {
    early_goal_verdicts.Otherwise({{false, "not yet"}});
  }

  struct PlanCheck {
    std::string task;
    std::vector<std::string> subtasks;
  };
  struct ProgramCheck {
    std::string subtask;
    std::string program;
    Knowledge knowledge;  // what the loop gave the verifier then
  };

  ObservationRequest Wants() const override { return wants; }
  Verdict CheckPlan(const std::string& task, const std::vector<std::string>& subtasks,
                    const Knowledge&) override {
    CountCall();
    checked_plans.push_back({task, subtasks});
    return plan_verdicts.Next(task);
  }
  Verdict CheckProgram(const std::string& subtask, const std::string& program,
                       const Knowledge& knowledge) override {
    CountCall();
    checked_programs.push_back({subtask, program, knowledge});
    return program_verdicts.Next(subtask);
  }
  Verdict CheckDiagnosis(const Diagnosis& diagnosis, const std::vector<ObjectEntry>&) override {
    CountCall();
    checked_diagnoses.push_back(diagnosis);
    return diagnosis_verdicts.Next(diagnosis.subtask);
  }
  Verdict ConfirmGoal(const std::string& goal, const Observation&) override {
    CountCall();
    confirmed_goals.push_back(goal);
    return goal_verdicts.Next(goal);
  }
  bool ConfirmsGoalEarly() const override { return checks_goal_early; }
  Verdict ConfirmGoalEarly(const std::string& goal, const Observation&) override {
    CountCall();
    early_goal_checks.push_back(goal);
    return early_goal_verdicts.Next(goal);
  }

  ObservationRequest wants;
  Script<Verdict> plan_verdicts;       // by task
  Script<Verdict> program_verdicts;    // by subtask
  Script<Verdict> diagnosis_verdicts;  // by the diagnosis' subtask
  Script<Verdict> goal_verdicts;       // by goal
  Script<Verdict> early_goal_verdicts;  // by goal; unscripted: the goal does not hold yet
  bool checks_goal_early = true;
  std::vector<PlanCheck> checked_plans;
  std::vector<ProgramCheck> checked_programs;
  std::vector<Diagnosis> checked_diagnoses;
  std::vector<std::string> confirmed_goals;
  std::vector<std::string> early_goal_checks;  // goals checked before their plan ended
};

}  // namespace replan::testing
