// The RePLan loop driven by plain scripted fake roles (fake_roles.h) and an executor without
// physics (fakes.h): what the loop does with the roles' answers, whatever implements them. How
// the language-model roles produce those answers is tested in llm_roles_test.cc.
#include "replan/agent/replan_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <tuple>

#include "fake_roles.h"
#include "fakes.h"

namespace replan {
namespace {

using nlohmann::json;
using testing::FakeExecutor;
using testing::FakePerceiver;
using testing::FakePlanner;
using testing::FakeTranslator;
using testing::FakeVerifier;

constexpr const char* kGoal = "Place the yellow cube inside the wooden cabinet.";
constexpr const char* kOpen = "Open the wooden cabinet";
constexpr const char* kMoveBlock = "Move the red block away from the cabinet handles";
constexpr const char* kPlace = "Place the yellow cube inside the wooden cabinet";
constexpr const char* kHandles = "Is anything passing through the handles of the wooden cabinet?";
constexpr const char* kWhereIsTheCube = "Where is the yellow cube?";

PerceiverAnswer Answer(const std::string& text, std::vector<std::string> objects) {
  PerceiverAnswer a;
  a.answer = text;
  a.agreeing_variants = 4;
  a.variants = 6;
  a.objects = std::move(objects);
  return a;
}

const PerceiverAnswer kBlockAnswer =
    Answer("The red block passes through both door handles and locks them.",
           {"red_block", "wooden_cabinet"});
const PerceiverAnswer kCubeOutsideAnswer =
    Answer("The yellow cube is still on the table, outside the cabinet.", {"yellow_cube"});

// The roles, the world and the run, with the T3 story scripted: plan [open, place]; opening
// fails; asked why, the perceiver sees the red block through the handles; the replan of "open"
// removes the block first. Every event of the run is kept.
struct Harness {
  explicit Harness(int max_role_calls = 300, const std::atomic<bool>* stop = nullptr)
      : run(trace, max_role_calls, stop) {
    trace.SetObserver([this](const json& e) { events.push_back(e); });
    planner.plans.On(kGoal, {{kOpen, kPlace}});
    planner.plans.On(kOpen, {{kMoveBlock, kOpen}});
    planner.questions.Otherwise({{kHandles}});
    perceiver.seen = {"wooden_cabinet", "yellow_cube", "red_block"};
    perceiver.answers.On(kHandles, {kBlockAnswer});
    translator.programs.On(kOpen, {testing::kOpenProgram});
    translator.programs.On(kMoveBlock, {testing::kRemoveBlockProgram});
    translator.programs.On(kPlace, {testing::kPlaceProgram});
    translator.programs.On(kGoal, {testing::kPlaceProgram});  // l2r: one program from the goal
  }

  RunSummary Run(LoopSettings settings = {}, const std::string& goal = kGoal) {
    ReplanLoop loop(settings, {&planner, &perceiver, &translator, &verifier}, executor, run);
    return loop.Run(goal);
  }

  std::vector<std::string> Kinds() const {
    std::vector<std::string> out;
    for (const auto& e : events) out.push_back(e["event"]);
    return out;
  }
  std::vector<json> EventsOf(const std::string& kind) const {
    std::vector<json> out;
    for (const auto& e : events) {
      if (e["event"] == kind) out.push_back(e);
    }
    return out;
  }
  int RoleCalls() const {
    return planner.calls() + perceiver.calls() + translator.calls() + verifier.calls();
  }

  FakeExecutor executor;
  std::vector<json> events;
  Trace trace;
  RunContext run;
  FakePlanner planner{run};
  FakePerceiver perceiver{run};
  FakeTranslator translator{run};
  FakeVerifier verifier{run};
};

// (subtask, depth, success) of every attempt, in order.
std::vector<std::tuple<std::string, int, bool>> Attempts(const Knowledge& k) {
  std::vector<std::tuple<std::string, int, bool>> out;
  for (const auto& a : k.attempts) out.emplace_back(a.subtask, a.depth, a.success);
  return out;
}

TEST(ReplanLoop, ReplansAroundTheBlockAndSucceeds) {
  Harness h;
  RunSummary s = h.Run();
  EXPECT_TRUE(h.executor.cube_inside);  // the task's success, as the harness would judge it
  EXPECT_FALSE(s.task_success);         // the loop never judges it
  EXPECT_TRUE(s.agent_success);
  EXPECT_EQ(s.stop_reason, "");
  EXPECT_EQ(s.replans, 1);
  EXPECT_EQ(s.motion_calls, 4);
  using A = std::tuple<std::string, int, bool>;
  EXPECT_EQ(Attempts(s.knowledge), (std::vector<A>{{kOpen, 0, false},
                                                   {kMoveBlock, 1, true},
                                                   {kOpen, 1, true},
                                                   {kPlace, 0, true}}));
  // The failed opening was asked about, with its failure known, and the perceiver got the
  // planner's question.
  ASSERT_EQ(h.planner.why_failed_calls.size(), 1u);
  EXPECT_EQ(h.planner.why_failed_calls[0].task, kOpen);
  ASSERT_EQ(h.planner.why_failed_calls[0].knowledge.attempts.size(), 1u);
  EXPECT_FALSE(h.planner.why_failed_calls[0].knowledge.attempts[0].success);
  EXPECT_EQ(h.perceiver.questions, std::vector<std::string>{kHandles});
  ASSERT_EQ(s.knowledge.diagnoses.size(), 1u);
  EXPECT_EQ(s.knowledge.diagnoses[0].subtask, kOpen);
  ASSERT_EQ(s.knowledge.diagnoses[0].answers.size(), 1u);
  EXPECT_EQ(s.knowledge.diagnoses[0].answers[0].question, kHandles);
  EXPECT_EQ(s.knowledge.diagnoses[0].answers[0].answer, kBlockAnswer.answer);
  EXPECT_EQ(s.knowledge.diagnoses[0].answers[0].agreeing_variants, 4);
  // The replan of "open" was planned knowing the diagnosis; the first plan knew none.
  ASSERT_EQ(h.planner.plan_calls.size(), 2u);
  EXPECT_EQ(h.planner.plan_calls[0].task, kGoal);
  EXPECT_TRUE(h.planner.plan_calls[0].knowledge.diagnoses.empty());
  EXPECT_EQ(h.planner.plan_calls[0].knowledge.seen_objects, h.perceiver.seen);
  EXPECT_EQ(h.planner.plan_calls[1].task, kOpen);
  ASSERT_EQ(h.planner.plan_calls[1].knowledge.diagnoses.size(), 1u);
  EXPECT_EQ(h.planner.plan_calls[1].knowledge.diagnoses[0].answers.at(0).answer,
            kBlockAnswer.answer);
  EXPECT_EQ(h.verifier.confirmed_goals, std::vector<std::string>{kGoal});
  // The goal was checked once before its plan ended: after the opening, with the placing to
  // come; never inside the plan for the failed opening, which is not the goal.
  EXPECT_EQ(h.verifier.early_goal_checks, std::vector<std::string>{kGoal});
  // The diagnosis verifier judged the answers with the failed motion's report.
  ASSERT_EQ(h.verifier.checked_diagnoses.size(), 1u);
  EXPECT_EQ(h.verifier.checked_diagnoses[0].motion_report, s.knowledge.attempts[0].summary);
  // The retried opening: its translator and its program verifier saw the program that had failed
  // and the diagnosis since; the trace marks the program as a repeat of a failed one.
  ASSERT_EQ(h.translator.inputs.size(), 4u);
  const TranslatorInput& retry = h.translator.inputs[2];
  EXPECT_EQ(retry.subtask, kOpen);
  ASSERT_EQ(retry.tried.size(), 1u);
  EXPECT_FALSE(retry.tried[0].success);
  EXPECT_EQ(retry.tried[0].program, testing::kOpenProgram);
  EXPECT_NE(retry.history.find(kBlockAnswer.answer), std::string::npos);
  EXPECT_TRUE(h.translator.inputs[0].tried.empty());
  ASSERT_EQ(h.verifier.checked_programs.size(), 4u);
  EXPECT_EQ(h.verifier.checked_programs[2].knowledge.AttemptsAt(kOpen).size(), 1u);
  EXPECT_EQ(h.verifier.checked_programs[2].knowledge.objects.size(), 3u);
  auto programs = h.EventsOf("program");
  ASSERT_EQ(programs.size(), 4u);
  EXPECT_FALSE(programs[0]["repeats_failed_program"].get<bool>());
  EXPECT_TRUE(programs[2]["repeats_failed_program"].get<bool>());
  EXPECT_EQ(s.knowledge.attempts[2].program, testing::kOpenProgram);
  // The summary counts what the roles reserved, per role and in all.
  EXPECT_EQ(s.model_calls, h.RoleCalls());
  EXPECT_EQ(s.roles["planner"].calls, h.planner.calls());
  EXPECT_EQ(s.roles["perceiver"].calls, h.perceiver.calls());
  EXPECT_EQ(s.roles["translator"].calls, h.translator.calls());
  EXPECT_EQ(s.roles["verifier"].calls, h.verifier.calls());
}

TEST(ReplanLoop, DepthAndReplanBoundsStopAPlannerThatKeepsFailing) {
  Harness h;
  h.planner.plans.On(kGoal, {{kOpen}});
  h.planner.plans.On(kOpen, {{kOpen}});  // never thinks of the block
  RunSummary s = h.Run();                // r = 2, p = 2
  EXPECT_FALSE(s.agent_success);
  EXPECT_FALSE(h.executor.cube_inside);
  EXPECT_EQ(s.stop_reason, "");
  // Solve(depth 0) -> 2 x Solve(depth 1) -> 2 x Solve(depth 2) each, which may not replan.
  EXPECT_EQ(h.planner.plan_calls.size(), 1u + 2 * (1 + 2));
  EXPECT_EQ(s.motion_calls, 7);
  EXPECT_EQ(s.replans, 2 + 2 * 2);
  int deepest = 0;
  for (const auto& e : h.EventsOf("plan")) deepest = std::max(deepest, e["depth"].get<int>());
  EXPECT_EQ(deepest, 2);
  EXPECT_TRUE(h.verifier.confirmed_goals.empty());  // the plan never ran to its end
  ASSERT_FALSE(h.EventsOf("subtask_failed").empty());
  EXPECT_EQ(h.EventsOf("subtask_failed").back()["depth"], 0);

  Harness small;
  small.planner.plans.On(kGoal, {{kOpen}});
  small.planner.plans.On(kOpen, {{kOpen}});
  LoopSettings settings;
  settings.max_depth = 1;
  settings.max_replans = 3;
  s = small.Run(settings);
  EXPECT_FALSE(s.agent_success);
  EXPECT_EQ(small.planner.plan_calls.size(), 1u + 3);
  EXPECT_EQ(s.replans, 3);
  EXPECT_EQ(s.motion_calls, 4);
}

TEST(ReplanLoop, MotionAndRoleCallLimitsEndTheRun) {
  Harness h;
  h.planner.plans.On(kOpen, {{kOpen}});
  LoopSettings settings;
  settings.max_motion_calls = 3;
  RunSummary s = h.Run(settings);
  EXPECT_EQ(s.stop_reason, "motion call limit");
  EXPECT_EQ(s.motion_calls, 3);
  EXPECT_EQ(h.executor.executed, 3);
  EXPECT_FALSE(s.agent_success);
  auto kinds = h.Kinds();
  ASSERT_GE(kinds.size(), 2u);
  EXPECT_EQ(kinds[kinds.size() - 2], "limit_reached");
  EXPECT_EQ(kinds.back(), "run_end");

  Harness limited(5);
  s = limited.Run();
  EXPECT_EQ(s.stop_reason, "model call limit");
  EXPECT_FALSE(s.agent_success);
  EXPECT_EQ(s.model_calls, 5);
  EXPECT_EQ(limited.RoleCalls(), 5);  // the call over the limit was never made
  ASSERT_EQ(limited.EventsOf("limit_reached").size(), 1u);
  EXPECT_EQ(limited.EventsOf("limit_reached")[0]["reason"], "model call limit");
}

TEST(ReplanLoop, InvalidProgramIsRepairedWithTheParserError) {
  Harness h;
  const std::string bad =
      "minimize_l2_distance_reward(\"palm\", \"wooden_cabinet_handel\")\n"
      "set_joint_fraction_reward(\"wooden_cabinet_right_door\", 1, primary_reward=True)";
  h.planner.plans.On("Open the wooden cabinet.", {{kOpen}});
  h.translator.programs.On(kOpen, {bad, testing::kOpenProgram});
  h.executor.blocked = false;
  RunSummary s = h.Run({}, "Open the wooden cabinet.");
  EXPECT_TRUE(s.agent_success);
  EXPECT_TRUE(h.executor.door_open);
  EXPECT_EQ(s.motion_calls, 1);
  ParseResult parsed = ParseRewardProgram(bad, h.executor.Names());
  ASSERT_FALSE(parsed.ok());
  const std::string errors = FormatProgramErrors(parsed.errors());
  EXPECT_NE(errors.find("wooden_cabinet_handel"), std::string::npos);
  ASSERT_EQ(h.translator.inputs.size(), 2u);
  EXPECT_EQ(h.translator.inputs[0].previous_error, "");
  EXPECT_EQ(h.translator.inputs[0].previous_program, "");
  EXPECT_EQ(h.translator.inputs[1].subtask, kOpen);
  EXPECT_EQ(h.translator.inputs[1].previous_error, errors);
  EXPECT_EQ(h.translator.inputs[1].previous_program, bad);
  // Only the program that parsed went to the verifier and was run.
  ASSERT_EQ(h.verifier.checked_programs.size(), 1u);
  EXPECT_EQ(h.verifier.checked_programs[0].program, testing::kOpenProgram);
}

TEST(ReplanLoop, ProgramStillInvalidAfterTwoRepairsFailsTheSubtask) {
  Harness h;
  h.planner.plans.On("Open the wooden cabinet.", {{kOpen}});
  h.translator.programs.On(kOpen, {"minimize_l2_distance_reward(\"palm\", \"kettle\")"});
  LoopSettings settings;
  settings.method = Method::kNoReplan;
  RunSummary s = h.Run(settings, "Open the wooden cabinet.");
  EXPECT_FALSE(s.agent_success);
  EXPECT_EQ(s.stop_reason, "");
  ASSERT_EQ(h.translator.inputs.size(), 3u);  // the first and two repairs
  for (size_t i = 1; i < 3; ++i) {
    EXPECT_NE(h.translator.inputs[i].previous_error.find("kettle"), std::string::npos) << i;
  }
  EXPECT_EQ(s.motion_calls, 0);
  EXPECT_EQ(h.executor.executed, 0);
  EXPECT_TRUE(h.verifier.checked_programs.empty());
  EXPECT_TRUE(h.verifier.confirmed_goals.empty());
  ASSERT_EQ(s.knowledge.attempts.size(), 1u);
  EXPECT_EQ(s.knowledge.attempts[0].subtask, kOpen);
  EXPECT_FALSE(s.knowledge.attempts[0].success);
}

TEST(ReplanLoop, ADiagnosisTheVerifierRejectsIsANoteNotADiagnosis) {
  Harness h;
  const PerceiverAnswer kettle =
      Answer("A green kettle stands in front of the door.", {"green kettle", "wooden_cabinet"});
  h.perceiver.answers.On(kHandles, {kettle});
  h.verifier.diagnosis_verdicts.On(kOpen, {{false, "the scene has no green kettle"}});
  LoopSettings settings;
  settings.max_replans = 1;
  settings.max_depth = 1;
  RunSummary s = h.Run(settings);
  ASSERT_EQ(h.verifier.checked_diagnoses.size(), 1u);
  EXPECT_EQ(h.verifier.checked_diagnoses[0].subtask, kOpen);
  EXPECT_EQ(h.verifier.checked_diagnoses[0].answers.at(0).answer, kettle.answer);
  EXPECT_TRUE(s.knowledge.diagnoses.empty());
  auto names_the_kettle = [](const std::vector<std::string>& notes) {
    return std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
      return n.find("the scene has no green kettle") != std::string::npos &&
             n.find(kOpen) != std::string::npos;
    });
  };
  EXPECT_TRUE(names_the_kettle(s.knowledge.notes));
  // The replan was planned without the rejected diagnosis but told why it was rejected.
  ASSERT_EQ(h.planner.plan_calls.size(), 2u);
  EXPECT_TRUE(h.planner.plan_calls[1].knowledge.diagnoses.empty());
  EXPECT_TRUE(names_the_kettle(h.planner.plan_calls[1].knowledge.notes));
}

struct Calls {
  std::map<Role, int> by_role;
  int plans = 0, questions = 0, motion = 0;
};

Calls CallsFor(Method method) {
  Harness h;
  LoopSettings settings;
  settings.method = method;
  RunSummary s = h.Run(settings);
  return {{{Role::kPlanner, h.planner.calls()},
           {Role::kPerceiver, h.perceiver.calls()},
           {Role::kTranslator, h.translator.calls()},
           {Role::kVerifier, h.verifier.calls()}},
          static_cast<int>(h.planner.plan_calls.size()),
          static_cast<int>(h.planner.why_failed_calls.size()),
          s.motion_calls};
}

TEST(ReplanLoop, EachAblationSkipsExactlyItsModule) {
  const std::vector<Method> methods = {Method::kReplan, Method::kNoVerifier, Method::kNoPerceiver,
                                       Method::kNoReplan, Method::kL2r};
  const std::vector<Role> roles = {Role::kPlanner, Role::kPerceiver, Role::kTranslator,
                                   Role::kVerifier};
  // The rule itself (the loop reads it too, so it is pinned here).
  const std::map<Method, std::vector<Role>> skipped = {
      {Method::kReplan, {}},
      {Method::kNoVerifier, {Role::kVerifier}},
      {Method::kNoPerceiver, {Role::kPerceiver}},
      {Method::kNoReplan, {Role::kPerceiver}},  // nobody asks it anything without replanning
      {Method::kL2r, {Role::kPlanner, Role::kPerceiver, Role::kVerifier}}};
  std::map<Method, Calls> calls;
  for (Method m : methods) {
    calls[m] = CallsFor(m);
    for (Role role : roles) {
      const auto& skip = skipped.at(m);
      const bool uses = std::find(skip.begin(), skip.end(), role) == skip.end();
      EXPECT_EQ(MethodUses(m, role), uses) << MethodName(m) << " role " << static_cast<int>(role);
      if (MethodUses(m, role)) {
        EXPECT_GT(calls[m].by_role[role], 0) << MethodName(m) << " role " << static_cast<int>(role);
      } else {
        EXPECT_EQ(calls[m].by_role[role], 0) << MethodName(m) << " role " << static_cast<int>(role);
      }
    }
  }
  // Without the verifier, everything else is asked as in the full loop.
  for (Role role : {Role::kPlanner, Role::kPerceiver, Role::kTranslator}) {
    EXPECT_EQ(calls[Method::kNoVerifier].by_role[role], calls[Method::kReplan].by_role[role]);
  }
  // Without the perceiver it still replans, but asks no questions nobody could answer.
  EXPECT_EQ(calls[Method::kNoPerceiver].questions, 0);
  EXPECT_GT(calls[Method::kNoPerceiver].plans, 1);
  // Without replanning: one plan, and the failed opening ends the run.
  EXPECT_EQ(calls[Method::kNoReplan].plans, 1);
  EXPECT_EQ(calls[Method::kNoReplan].questions, 0);
  EXPECT_EQ(calls[Method::kNoReplan].motion, 1);
}

TEST(ReplanLoop, LanguageToRewardsMakesExactlyOneTranslatorCall) {
  Harness h;
  h.executor.blocked = false;
  h.executor.door_open = true;
  LoopSettings settings;
  settings.method = Method::kL2r;
  RunSummary s = h.Run(settings);
  ASSERT_EQ(h.translator.inputs.size(), 1u);
  EXPECT_EQ(h.planner.calls(), 0);
  EXPECT_EQ(h.perceiver.calls(), 0);
  EXPECT_EQ(h.verifier.calls(), 0);
  EXPECT_EQ(s.model_calls, 1);
  EXPECT_EQ(s.motion_calls, 1);
  EXPECT_TRUE(h.executor.cube_inside);
  EXPECT_TRUE(s.agent_success);
  // The translator was given the goal as its subtask and the scene's objects, and no names to
  // ground to (the baseline's program is taken as written).
  const TranslatorInput& input = h.translator.inputs[0];
  EXPECT_EQ(input.subtask, kGoal);
  EXPECT_EQ(input.goal, kGoal);
  ASSERT_EQ(input.objects.size(), h.executor.Objects().size());
  EXPECT_EQ(input.objects[1].parts, std::vector<std::string>{"red_block_right_side"});
  EXPECT_TRUE(input.valid_names.empty());
}

TEST(ReplanLoop, AnEmptyPlanEndsInAClearFailure) {
  Harness h;
  h.planner.plans.On(kGoal, {std::vector<std::string>{}});
  RunSummary s = h.Run();
  EXPECT_FALSE(s.agent_success);
  EXPECT_EQ(s.stop_reason, "");
  EXPECT_EQ(s.motion_calls, 0);
  EXPECT_EQ(h.translator.calls(), 0);
  EXPECT_TRUE(h.verifier.checked_plans.empty());  // nothing to check
  EXPECT_TRUE(h.verifier.confirmed_goals.empty());
  auto kinds = h.Kinds();
  ASSERT_GE(kinds.size(), 2u);
  EXPECT_EQ(kinds[kinds.size() - 2], "no_plan");
  EXPECT_EQ(kinds.back(), "run_end");
  auto no_plan = h.EventsOf("no_plan");
  ASSERT_EQ(no_plan.size(), 1u);
  EXPECT_EQ(no_plan[0]["task"], kGoal);
  EXPECT_EQ(no_plan[0]["depth"], 0);
}

TEST(ReplanLoop, StopFlagEndsTheRunAtTheNextEvent) {
  std::atomic<bool> stop{false};
  Harness h(0, &stop);
  h.executor.on_execute = [&] { stop = true; };
  RunSummary s = h.Run();
  EXPECT_EQ(s.stop_reason, "interrupted");
  EXPECT_FALSE(s.agent_success);
  EXPECT_EQ(s.motion_calls, 1);
  EXPECT_TRUE(h.planner.why_failed_calls.empty());  // no role was asked after the stop
  EXPECT_EQ(h.translator.calls(), 1);
  auto kinds = h.Kinds();
  ASSERT_GE(kinds.size(), 3u);
  EXPECT_EQ(kinds[kinds.size() - 3], "motion");
  EXPECT_EQ(kinds[kinds.size() - 2], "interrupted");
  EXPECT_EQ(kinds.back(), "run_end");
}

TEST(ReplanLoop, AGoalNotConfirmedIsDiagnosedAndSolvedAgain) {
  // The first plan opens the door and forgets the cube: it runs to its end, but the verifier
  // does not see the goal achieved.
  Harness h;
  h.executor.blocked = false;
  h.planner.plans.On(kGoal, {{kOpen}, {kPlace}});
  h.planner.questions.On(kGoal, {{kWhereIsTheCube}});
  h.perceiver.answers.On(kWhereIsTheCube, {kCubeOutsideAnswer});
  h.verifier.goal_verdicts.On(kGoal, {{false, "the cube is still outside the cabinet"},
                                      {true, "the cube is inside"}});
  RunSummary s = h.Run();
  EXPECT_TRUE(s.agent_success);
  EXPECT_TRUE(h.executor.cube_inside);
  EXPECT_EQ(s.stop_reason, "");
  EXPECT_EQ(s.replans, 1);
  EXPECT_EQ(h.verifier.confirmed_goals, (std::vector<std::string>{kGoal, kGoal}));
  // The goal itself was diagnosed: the planner asked about it, the perceiver answered.
  ASSERT_EQ(h.planner.why_failed_calls.size(), 1u);
  EXPECT_EQ(h.planner.why_failed_calls[0].task, kGoal);
  EXPECT_EQ(h.perceiver.questions, std::vector<std::string>{kWhereIsTheCube});
  ASSERT_EQ(s.knowledge.diagnoses.size(), 1u);
  EXPECT_EQ(s.knowledge.diagnoses[0].subtask, kGoal);
  EXPECT_EQ(s.knowledge.diagnoses[0].answers.at(0).answer, kCubeOutsideAnswer.answer);
  // ... and solved again at depth 1, knowing the diagnosis and the verifier's reason.
  ASSERT_EQ(h.planner.plan_calls.size(), 2u);
  EXPECT_EQ(h.planner.plan_calls[1].task, kGoal);
  const Knowledge& replan = h.planner.plan_calls[1].knowledge;
  ASSERT_EQ(replan.diagnoses.size(), 1u);
  EXPECT_TRUE(std::any_of(replan.notes.begin(), replan.notes.end(), [](const std::string& n) {
    return n.find("the cube is still outside the cabinet") != std::string::npos;
  }));
  using A = std::tuple<std::string, int, bool>;
  EXPECT_EQ(Attempts(s.knowledge), (std::vector<A>{{kOpen, 0, true}, {kPlace, 1, true}}));
  auto plans = h.EventsOf("plan");
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(plans[1]["depth"], 1);

  // Never confirmed: the goal is replanned at most p times and the run is not believed done.
  for (int p : {1, 3}) {
    Harness never;
    never.executor.blocked = false;
    never.planner.plans.On(kGoal, {{kOpen}});
    never.planner.questions.On(kGoal, {{kWhereIsTheCube}});
    never.perceiver.answers.On(kWhereIsTheCube, {kCubeOutsideAnswer});
    never.verifier.goal_verdicts.On(kGoal, {{false, "the cube is still outside the cabinet"}});
    LoopSettings settings;
    settings.max_replans = p;
    s = never.Run(settings);
    EXPECT_FALSE(s.agent_success) << p;
    EXPECT_EQ(s.stop_reason, "") << p;
    EXPECT_EQ(s.replans, p);
    EXPECT_EQ(never.verifier.confirmed_goals.size(), static_cast<size_t>(1 + p));
    EXPECT_EQ(never.planner.why_failed_calls.size(), static_cast<size_t>(p));
    EXPECT_EQ(never.planner.plan_calls.size(), static_cast<size_t>(1 + p));
  }

  // Confirmed only the second time: agent_success follows the last confirmation.
  Harness late;
  late.executor.blocked = false;
  late.planner.plans.On(kGoal, {{kOpen}});
  late.verifier.goal_verdicts.On(kGoal, {{false, "not yet"}, {true, "now it is"}});
  s = late.Run();
  EXPECT_TRUE(s.agent_success);
  EXPECT_EQ(late.verifier.confirmed_goals.size(), 2u);
  EXPECT_EQ(s.replans, 1);

  // Without replanning the unconfirmed goal is a failure, not replanned.
  Harness once;
  once.executor.blocked = false;
  once.planner.plans.On(kGoal, {{kOpen}});
  once.verifier.goal_verdicts.On(kGoal, {{false, "the cube is still outside the cabinet"}});
  LoopSettings settings;
  settings.method = Method::kNoReplan;
  s = once.Run(settings);
  EXPECT_FALSE(s.agent_success);
  EXPECT_EQ(s.replans, 0);
  EXPECT_EQ(once.verifier.confirmed_goals.size(), 1u);
  EXPECT_TRUE(once.planner.why_failed_calls.empty());
  EXPECT_EQ(once.planner.plan_calls.size(), 1u);
}

// For each WhyFailed call, how many attempts the planner knew of then, against the
// after_attempts of the diagnosis that call led to, in the knowledge of the last plan asked.
void ExpectDiagnosesCountTheAttemptsBefore(const FakePlanner& planner,
                                           const std::vector<int>& expected) {
  ASSERT_FALSE(planner.plan_calls.empty());
  const Knowledge& last = planner.plan_calls.back().knowledge;
  ASSERT_EQ(last.diagnoses.size(), planner.why_failed_calls.size());
  std::vector<int> after;
  for (size_t i = 0; i < last.diagnoses.size(); ++i) {
    const Knowledge& asked = planner.why_failed_calls[i].knowledge;
    after.push_back(last.diagnoses[i].after_attempts);
    EXPECT_EQ(last.diagnoses[i].subtask, planner.why_failed_calls[i].task) << i;
    EXPECT_EQ(last.diagnoses[i].after_attempts, static_cast<int>(asked.attempts.size())) << i;
  }
  EXPECT_EQ(after, expected);
}

TEST(ReplanLoop, EveryDiagnosisRecordsTheAttemptsMadeBeforeIt) {
  // Nested replanning: one diagnosis after each failed opening but the last.
  Harness h;
  h.planner.plans.On(kGoal, {{kOpen}});
  h.planner.plans.On(kOpen, {{kOpen}});
  RunSummary s = h.Run();
  ExpectDiagnosesCountTheAttemptsBefore(h.planner, {1, 2, 3, 4, 5, 6});
  EXPECT_EQ(s.knowledge.diagnoses.size(), 6u);

  // A failed subtask, then the goal itself not confirmed after four attempts.
  Harness t3;
  t3.planner.questions.On(kGoal, {{kWhereIsTheCube}});
  t3.perceiver.answers.On(kWhereIsTheCube, {kCubeOutsideAnswer});
  t3.verifier.goal_verdicts.On(kGoal, {{false, "not inside"}, {true, "inside"}});
  s = t3.Run();
  EXPECT_TRUE(s.agent_success);
  ExpectDiagnosesCountTheAttemptsBefore(t3.planner, {1, 4});
  ASSERT_EQ(s.knowledge.diagnoses.size(), 2u);
  EXPECT_EQ(s.knowledge.diagnoses[1].subtask, kGoal);
  EXPECT_EQ(s.knowledge.diagnoses[1].after_attempts, 4);
}

TEST(ReplanLoop, AFailedStepWhoseGoalHoldsAfterAllCountsAsDone) {
  // The place motion times out with the cube already inside; the replan finds nothing to do.
  auto harness = [](Harness& h) {
    h.executor.blocked = false;
    h.executor.place_stops_short = true;
    h.planner.plans.On(kPlace, {{}});
  };
  Harness h;
  harness(h);
  h.verifier.early_goal_verdicts.On(kPlace, {{true, "the cube is inside the cabinet"}});
  RunSummary s = h.Run();
  EXPECT_TRUE(s.agent_success);
  EXPECT_EQ(s.motion_calls, 2);
  auto checks = h.EventsOf("step_check");
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_EQ(checks[0]["task"], kPlace);
  EXPECT_TRUE(checks[0]["accept"].get<bool>());
  EXPECT_TRUE(h.EventsOf("no_plan").empty());

  // Not seen done: no plan, and the step fails as before.
  Harness unseen;
  harness(unseen);
  s = unseen.Run();
  EXPECT_FALSE(s.agent_success);
  EXPECT_FALSE(unseen.EventsOf("no_plan").empty());
  // Without a verifier nothing is checked.
  Harness unverified;
  harness(unverified);
  LoopSettings settings;
  settings.method = Method::kNoVerifier;
  s = unverified.Run(settings);
  EXPECT_FALSE(s.agent_success);
  EXPECT_TRUE(unverified.EventsOf("step_check").empty());
}

TEST(ReplanLoop, AGoalSeenAchievedAfterASubtaskSkipsTheRestOfThePlan) {
  // A plan with a subtask more than the goal needs: once the cube is in, the block need not move.
  auto harness = [](Harness& h) {
    h.executor.blocked = false;
    h.planner.plans.On(kGoal, {{kOpen, kPlace, kMoveBlock}});
    h.verifier.early_goal_verdicts.On(kGoal, {{false, "the cube is still outside"},
                                              {true, "the cube is inside the cabinet"}});
  };
  Harness h;
  harness(h);
  RunSummary s = h.Run();
  EXPECT_TRUE(s.agent_success);
  EXPECT_TRUE(h.executor.cube_inside);
  EXPECT_EQ(s.motion_calls, 2);
  EXPECT_EQ(h.verifier.early_goal_checks, (std::vector<std::string>{kGoal, kGoal}));
  EXPECT_TRUE(h.verifier.confirmed_goals.empty());  // the early check was the confirmation
  auto checks = h.EventsOf("goal_check");
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[0]["after"], kOpen);
  EXPECT_FALSE(checks[0]["accept"].get<bool>());
  EXPECT_EQ(checks[1]["after"], kPlace);
  EXPECT_TRUE(checks[1]["accept"].get<bool>());
  // Each check looked at the scene afresh.
  int looks = 0;
  for (const auto& e : h.EventsOf("image")) looks += e["why"].get<std::string>().rfind("check goal", 0) == 0;
  EXPECT_EQ(looks, 2);

  // Switched off, or without a verifier, or with a verifier that does not check early: the
  // whole plan runs.
  Harness off;
  harness(off);
  LoopSettings settings;
  settings.check_goal_early = false;
  s = off.Run(settings);
  EXPECT_EQ(s.motion_calls, 3);
  EXPECT_TRUE(off.verifier.early_goal_checks.empty());
  EXPECT_EQ(off.verifier.confirmed_goals.size(), 1u);
  Harness unverified;
  harness(unverified);
  settings = {};
  settings.method = Method::kNoVerifier;
  s = unverified.Run(settings);
  EXPECT_EQ(s.motion_calls, 3);
  EXPECT_TRUE(unverified.verifier.early_goal_checks.empty());
  Harness late;
  harness(late);
  late.verifier.checks_goal_early = false;
  s = late.Run();
  EXPECT_EQ(s.motion_calls, 3);
  EXPECT_TRUE(late.verifier.early_goal_checks.empty());
}

TEST(ReplanLoop, AnInconclusiveDiagnosisIsKeptMarkedAndTheReplanKnowsIt) {
  Harness h;
  h.verifier.diagnosis_verdicts.On(
      kOpen, {{true, "the answers name no single cause; something in the handles is likeliest",
               true}});
  RunSummary s = h.Run();
  EXPECT_TRUE(s.agent_success);
  ASSERT_EQ(s.knowledge.diagnoses.size(), 1u);
  EXPECT_TRUE(s.knowledge.diagnoses[0].inconclusive);
  EXPECT_TRUE(s.knowledge.diagnoses[0].accepted);
  auto verdicts = h.EventsOf("diagnosis_verdict");
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_TRUE(verdicts[0]["accept"].get<bool>());
  EXPECT_TRUE(verdicts[0]["inconclusive"].get<bool>());
  // The replan of the opening was planned with it, marked as inconclusive in the history.
  ASSERT_EQ(h.planner.plan_calls.size(), 2u);
  const Knowledge& replan = h.planner.plan_calls[1].knowledge;
  ASSERT_EQ(replan.diagnoses.size(), 1u);
  EXPECT_NE(replan.HistoryText().find("is inconclusive (it names no single cause): the answers "
                                      "name no single cause; something in the handles is likeliest"),
            std::string::npos);
  EXPECT_NE(replan.HistoryText().find(kBlockAnswer.answer), std::string::npos);

  // A conclusive diagnosis is not marked.
  Harness plain;
  s = plain.Run();
  ASSERT_EQ(s.knowledge.diagnoses.size(), 1u);
  EXPECT_FALSE(s.knowledge.diagnoses[0].inconclusive);
  EXPECT_EQ(s.knowledge.HistoryText().find("inconclusive"), std::string::npos);
}

TEST(ReplanLoop, APerceiverThatListsAgainCorrectsItsFirstListForTheReplan) {
  Harness h;
  h.perceiver.seen = {"wooden cabinet", "white rectangular block", "red block"};  // the gripper
  h.perceiver.seen_later = {"wooden cabinet", "red block", "yellow cube"};
  h.perceiver.lists_again = true;
  RunSummary s = h.Run();
  EXPECT_TRUE(s.agent_success);
  EXPECT_EQ(h.perceiver.looks, 2);  // the start and the one diagnosis
  ASSERT_EQ(h.planner.plan_calls.size(), 2u);
  EXPECT_EQ(h.planner.plan_calls[0].knowledge.seen_objects, h.perceiver.seen);
  EXPECT_EQ(h.planner.plan_calls[1].knowledge.seen_objects, h.perceiver.seen_later);
  auto lists = h.EventsOf("objects_seen");
  ASSERT_EQ(lists.size(), 2u);
  EXPECT_EQ(lists[1]["why"], std::string("diagnose ") + kOpen);

  // A perceiver that does not list again (the offline one) keeps its first list.
  Harness once;
  once.perceiver.seen_later = {"something else"};
  s = once.Run();
  EXPECT_EQ(once.perceiver.looks, 1);
  EXPECT_EQ(s.knowledge.seen_objects, once.perceiver.seen);
}

TEST(ReplanLoop, ADiagnosisShowsThePerceiverWhereTheFailedMotionEnded) {
  Harness h;
  h.perceiver.wants.motion_end = true;
  RunSummary s = h.Run();
  EXPECT_TRUE(s.agent_success);
  // The one question about the failed opening was answered with the retracted view and the view
  // of where the opening stopped.
  ASSERT_EQ(h.perceiver.answer_views.size(), 1u);
  EXPECT_EQ(h.perceiver.answer_views[0], 2);
  int with_end = 0;
  for (const auto& e : h.EventsOf("image")) {
    const bool diagnosis = e["why"].get<std::string>().rfind("diagnose", 0) == 0;
    EXPECT_EQ(e.contains("motion_end_file"), diagnosis) << e.dump();
    with_end += e.contains("motion_end_file");
  }
  EXPECT_EQ(with_end, 1);
  // The last look (the goal's confirmation) did not ask for it.
  EXPECT_FALSE(h.executor.last_request.motion_end);

  // A subtask that failed without a motion (no program) shows no motion-end view.
  Harness unwritten;
  unwritten.perceiver.wants.motion_end = true;
  unwritten.translator.programs.On(kOpen, {""});
  LoopSettings settings;
  settings.max_replans = 1;
  settings.max_depth = 1;
  unwritten.Run(settings);
  ASSERT_FALSE(unwritten.perceiver.answer_views.empty());
  EXPECT_EQ(unwritten.perceiver.answer_views[0], 1);
}

TEST(ReplanLoop, MethodNamesRoundTrip) {
  for (Method m : {Method::kReplan, Method::kNoVerifier, Method::kNoPerceiver, Method::kNoReplan,
                   Method::kL2r}) {
    EXPECT_EQ(ParseMethod(MethodName(m)), m);
  }
  EXPECT_THROW(ParseMethod("full"), std::exception);
}

}  // namespace
}  // namespace replan
