// The RePLan loop (spec §1, Algorithm 1): plan -> verify -> for each subtask translate -> verify
// -> execute; on failure ask why (questions -> perceiver consensus -> verifier), record the
// diagnosis and solve the failed subtask recursively with a new plan, bounded by the recursion
// depth r and the replans p, and by global limits on motion and model calls. The ablations and
// the Language-to-Rewards baseline are switches of the same loop (docs/agent.md).
#pragma once

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "replan/agent/observation.h"
#include "replan/agent/roles.h"
#include "replan/agent/run_context.h"
#include "replan/agent/trace.h"
#include "replan/control/motion_controller.h"
#include "replan/control/reward_program.h"

namespace replan {

// How the agent meets the world: run a program, look at the scene. Tests give a fake one. The
// task's success predicate is not here: the harness judges a run, the agent never sees it.
class Executor {
 public:
  virtual ~Executor() = default;
  // The scene's catalogue objects with this run's colours.
  virtual std::vector<ObjectEntry> Objects() const = 0;
  // The names a reward program may use.
  virtual ProgramNames Names() const = 0;
  // Runs a validated program from the current state.
  virtual MotionResult Execute(const RewardProgram& program) = 0;
  // Renders the scene camera (arm retracted) as `request` asks.
  virtual Observation Observe(const ObservationRequest& request) = 0;
};

enum class Method {
  kReplan,       // the full loop
  kNoVerifier,   // no verifier calls (nothing screened, the goal is not confirmed)
  kNoPerceiver,  // no perceiver calls: the object list is all the planner gets
  kNoReplan,     // the first plan only; a failed subtask fails the run
  kL2r,          // Language to Rewards: one translator call from the goal, no planner/perceiver
};
// "replan", "no-verifier", ...
const char* MethodName(Method method);
// The inverse; throws InputError listing the valid names.
Method ParseMethod(const std::string& name);

enum class Role { kPlanner, kPerceiver, kTranslator, kVerifier };
// Whether `method` calls `role` at all (the one place this rule is written).
bool MethodUses(Method method, Role role);

struct LoopSettings {
  Method method = Method::kReplan;
  int max_depth = 2;          // r: recursion depth of replanning
  int max_replans = 2;        // p: replanning stages per failed subtask
  int max_motion_calls = 40;  // programs executed per run; <= 0: unlimited
  int program_repairs = 2;    // translator retries with the parser's/verifier's error
  int plan_attempts = 2;      // plans asked when the verifier rejects one
  // After each subtask of a plan for the goal but its last, ask a verifier that checks early
  // (Verifier::ConfirmsGoalEarly) whether the goal already holds; if so the rest is skipped.
  bool check_goal_early = true;
};

// The roles the loop calls. The verifier and perceiver may be null only for the methods that
// skip them.
struct Roles {
  HighLevelPlanner* planner = nullptr;
  Perceiver* perceiver = nullptr;
  Translator* translator = nullptr;
  Verifier* verifier = nullptr;
};

struct RunSummary {
  bool task_success = false;    // by the task's predicate: set by the harness, never by the loop
  bool agent_success = false;   // as the agent believes (plan done and, with a verifier, confirmed)
  std::string stop_reason;      // "" when the loop ran to its end, else e.g. "interrupted"
  std::string model_error;      // stop_reason "model unreachable": the model's last error
  int subtasks = 0;             // subtasks executed (or attempted)
  int replans = 0;              // recursive replanning stages started
  int motion_calls = 0;
  int64_t model_calls = 0;      // role requests (model requests, or offline role calls)
  int64_t input_tokens = 0, output_tokens = 0;
  double cost_usd = 0;
  double wall_time_s = 0;
  double motion_time_s = 0;     // wall time inside the motion controller
  double observe_time_s = 0;    // wall time rendering what the roles look at
  std::map<std::string, RoleStats> roles;  // by role name
  Knowledge knowledge;                     // everything learnt
};
nlohmann::json ToJson(const RunSummary& summary);

class ReplanLoop {
 public:
  // `context` counts the role calls and holds their limit; its stop flag also stops the loop
  // between events.
  ReplanLoop(LoopSettings settings, Roles roles, Executor& executor, RunContext& context);
  // Runs `goal` to the end, a limit or a stop; writes run_start ... run_end events.
  RunSummary Run(const std::string& goal);

 private:
  bool Solve(const std::string& task, int depth);
  bool SolveL2r(const std::string& goal);
  // Asks the verifier whether a fresh look shows `goal` achieved.
  bool ConfirmGoal(const std::string& goal);
  // After `subtask` of a plan for the goal, with more subtasks to come: whether the goal already
  // holds (only when the settings and the verifier allow the check; false otherwise).
  bool GoalReachedEarly(const std::string& task, const std::string& subtask);
  // A replan found nothing to do for the failed step `task`: true when a fresh look shows the
  // step's goal holds after all (a motion can stop just short of its threshold with the work
  // done). Needs a verifier that judges goals from a look.
  bool AlreadyDone(const std::string& task);
  // Plans `task`, with the verifier's reasons fed back when it rejects a plan.
  std::vector<std::string> MakePlan(const std::string& task, int depth);
  // Translates (with repairs), verifies and executes one subtask.
  bool Execute(const std::string& subtask, int depth);
  // Asks the planner's questions to the perceiver and has the verifier check the answers.
  void Diagnose(const std::string& subtask, int depth);
  // The program for `subtask` (its text in `text`) or nullopt when it could not be had within
  // the repairs.
  std::optional<RewardProgram> Translate(const std::string& subtask, int depth, std::string* text);
  bool Enabled(Role role) const { return MethodUses(settings_.method, role); }
  // Looks at the scene as the enabled perceiver and verifier want; the trace gets its image.
  // The view of where the last motion ended is kept only with `motion_end` (a diagnosis of the
  // motion that just failed).
  Observation Look(const std::string& why, bool motion_end = false);
  void Event(nlohmann::json event);

  LoopSettings settings_;
  Roles roles_;
  Executor& executor_;
  RunContext& context_;
  Knowledge knowledge_;
  ProgramNames names_;
  bool goal_confirmed_ = false;  // the verifier saw the goal achieved before the plan ended
  int subtasks_ = 0;
  int replans_ = 0;
  int motion_calls_ = 0;
  double motion_time_s_ = 0;
  double observe_time_s_ = 0;
};

// "timeout after 2 attempts, 1000 steps; primary cost 0.80 -> 0.79; touched blue_mug".
std::string SummarizeMotion(const MotionResult& result);

}  // namespace replan
