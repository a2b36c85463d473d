// The RePLan loop with a scripted model and an executor without physics.
#include "replan/agent/replan_loop.h"

#include <gtest/gtest.h>

#include "fakes.h"
#include "replan/agent/llm_roles.h"

namespace replan {
namespace {

using testing::FakeExecutor;
using testing::LineAfter;
using testing::ScriptedModel;
using testing::UserText;

// The T3 story: plan [open, place]; opening fails; the perceiver sees the red block through the
// handles (4 of 6 views); the replan of "open" removes the block first.
void ScriptT3(ScriptedModel& model) {
  model.On("planner/plan", [](const ChatRequest& r) {
    std::string task = LineAfter(UserText(r), "Task to plan now");
    if (task.find("Open") == 0) {
      return std::string(R"({"reasoning":"the block jams the doors","subtasks":)"
                         R"(["Move the red block away from the cabinet handles",)"
                         R"("Open the wooden cabinet"]})");
    }
    return std::string(R"({"reasoning":"door first","subtasks":["Open the wooden cabinet",)"
                       R"("Place the yellow cube inside the wooden cabinet"]})");
  });
  model.Queue("planner/questions",
              {R"({"questions":["Is anything passing through the handles of the wooden cabinet?"]})"});
  model.Queue("perceiver/objects", {R"({"objects":["wooden cabinet","yellow cube","red block"]})"});
  model.On("perceiver/perceiver_answer", [](const ChatRequest& r) {
    // Variants 2 and 5 of the six wordings see nothing; the rest see the block.
    std::string text = UserText(r);
    bool blind = text.find("Look carefully") != std::string::npos ||
                 text.find("how the objects touch") != std::string::npos;
    return std::string(blind ? R"({"answer":"No, nothing is in the handles."})"
                             : R"({"answer":"Yes, the red block passes through both handles."})");
  });
  model.Queue("consensus/consensus",
              {R"({"answer":"The red block passes through both door handles and locks them.",)"
               R"("agreeing_variants":4,"objects":["red_block","wooden_cabinet"]})"});
  model.On("translator/reward_program", [](const ChatRequest& r) {
    std::string subtask = LineAfter(UserText(r), "Subtask to write a program for");
    if (subtask.find("red block") != std::string::npos) return testing::Program(testing::kRemoveBlockProgram);
    if (subtask.find("cube") != std::string::npos) return testing::Program(testing::kPlaceProgram);
    return testing::Program(testing::kOpenProgram);
  });
  model.Queue("verifier/verdict", {R"({"accept":true,"reason":"fine"})"});
}

struct Harness {
  ScriptedModel model;
  FakeExecutor executor;
  Trace trace;
  RunContext run{trace, 300};
  RoleContext context{model, run};
  LlmPlanner planner{context};
  LlmPerceiver perceiver{context};
  LlmTranslator translator{context, "API DOC"};
  LlmVerifier verifier{context};

  RunSummary Run(LoopSettings settings, const std::string& goal =
                                            "Place the yellow cube inside the wooden cabinet.") {
    ReplanLoop loop(settings, {&planner, &perceiver, &translator, &verifier}, executor, run);
    return loop.Run(goal);
  }
};

TEST(ReplanLoop, ReplansAroundTheBlockAndSucceeds) {
  Harness h;
  ScriptT3(h.model);
  RunSummary s = h.Run({});
  EXPECT_TRUE(h.executor.cube_inside);  // the task's success, as the harness would judge it
  EXPECT_FALSE(s.task_success);         // the loop never judges it
  EXPECT_TRUE(s.agent_success);
  EXPECT_EQ(s.stop_reason, "");
  EXPECT_EQ(s.replans, 1);
  EXPECT_EQ(s.motion_calls, 4);  // open (fails), remove, open, place
  EXPECT_EQ(h.model.Calls("perceiver/perceiver_answer"), 6);
  EXPECT_EQ(h.model.Calls("consensus"), 1);
  ASSERT_EQ(s.knowledge.diagnoses.size(), 1u);
  EXPECT_EQ(s.knowledge.diagnoses[0].answers[0].agreeing_variants, 4);
  // The replan saw the diagnosis.
  auto plans = h.model.Requests("planner/plan");
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_NE(UserText(plans[1]).find("red block passes through both door handles"),
            std::string::npos);
  EXPECT_EQ(s.model_calls, h.model.Calls("planner") + h.model.Calls("perceiver") +
                               h.model.Calls("consensus") + h.model.Calls("translator") +
                               h.model.Calls("verifier"));
}

TEST(ReplanLoop, DepthAndReplanBoundsStopAModelThatKeepsFailing) {
  Harness h;
  ScriptT3(h.model);
  h.model.Queue("planner/plan", {R"({"reasoning":"again","subtasks":["Open the wooden cabinet"]})"});
  LoopSettings settings;  // r = 2, p = 2
  RunSummary s = h.Run(settings);
  EXPECT_FALSE(s.agent_success);
  EXPECT_FALSE(h.executor.cube_inside);
  EXPECT_EQ(s.stop_reason, "");
  // Solve(depth 0) -> 2 x Solve(depth 1) -> 2 x Solve(depth 2), which may not replan.
  EXPECT_EQ(h.model.Calls("planner/plan"), 1 + 2 * (1 + 2));
  EXPECT_EQ(s.motion_calls, 7);
  EXPECT_EQ(s.replans, 2 + 2 * 2);

  Harness small;
  ScriptT3(small.model);
  small.model.Queue("planner/plan",
                    {R"({"reasoning":"again","subtasks":["Open the wooden cabinet"]})"});
  settings.max_depth = 1;
  settings.max_replans = 3;
  s = small.Run(settings);
  EXPECT_EQ(small.model.Calls("planner/plan"), 1 + 3);
  EXPECT_EQ(s.replans, 3);
}

TEST(ReplanLoop, MotionAndModelCallLimitsEndTheRun) {
  Harness h;
  ScriptT3(h.model);
  h.model.Queue("planner/plan", {R"({"reasoning":"again","subtasks":["Open the wooden cabinet"]})"});
  LoopSettings settings;
  settings.max_motion_calls = 3;
  RunSummary s = h.Run(settings);
  EXPECT_EQ(s.stop_reason, "motion call limit");
  EXPECT_EQ(s.motion_calls, 3);
  EXPECT_FALSE(s.agent_success);

  ScriptedModel model;
  ScriptT3(model);
  FakeExecutor executor;
  Trace trace;
  RunContext run(trace, 5);
  RoleContext context(model, run);
  LlmPlanner planner(context);
  LlmPerceiver perceiver(context);
  LlmTranslator translator(context, "API DOC");
  LlmVerifier verifier(context);
  ReplanLoop loop({}, {&planner, &perceiver, &translator, &verifier}, executor, run);
  s = loop.Run("Place the yellow cube inside the wooden cabinet.");
  EXPECT_EQ(s.stop_reason, "model call limit");
  EXPECT_LE(model.Calls("planner") + model.Calls("perceiver") + model.Calls("translator") +
                model.Calls("verifier") + model.Calls("consensus"),
            5);
}

TEST(ReplanLoop, InvalidProgramIsRepairedWithTheParserError) {
  Harness h;
  ScriptT3(h.model);
  const std::string bad =
      "minimize_l2_distance_reward(\"palm\", \"wooden_cabinet_handel\")\n"
      "set_joint_fraction_reward(\"wooden_cabinet_right_door\", 1, primary_reward=True)";
  h.model.Queue("translator/reward_program",
                {testing::Program(bad), testing::Program(testing::kOpenProgram)});
  h.model.Queue("planner/plan", {R"({"reasoning":"x","subtasks":["Open the wooden cabinet"]})"});
  h.executor.blocked = false;
  RunSummary s = h.Run({}, "Open the wooden cabinet.");
  EXPECT_TRUE(s.agent_success);
  auto requests = h.model.Requests("translator");
  ASSERT_EQ(requests.size(), 2u);
  ParseResult parsed = ParseRewardProgram(bad, h.executor.Names());
  ASSERT_FALSE(parsed.ok());
  const std::string errors = FormatProgramErrors(parsed.errors());
  EXPECT_NE(errors.find("wooden_cabinet_handel"), std::string::npos);
  EXPECT_EQ(UserText(requests[0]).find(errors), std::string::npos);
  EXPECT_NE(UserText(requests[1]).find(errors), std::string::npos);
  EXPECT_NE(UserText(requests[1]).find(bad), std::string::npos);
}

TEST(ReplanLoop, NamesInTheModelsOwnWordsAreGroundedWithoutARepair) {
  Harness h;
  ScriptT3(h.model);
  h.model.Queue("planner/plan",
                {R"({"reasoning":"x","subtasks":["Move the red bar away from the handles"]})"});
  h.model.Queue("translator/reward_program",
                {testing::Program("minimize_l2_distance_reward(\"palm\", \"the red bar\")\n"
                                  "maximize_l2_distance_reward(\"red bar\", \"cabinet's right "
                                  "handle\", primary_reward=True)")});
  std::vector<nlohmann::json> grounding;
  h.trace.SetObserver([&](const nlohmann::json& e) {
    if (e["event"] == "grounding") grounding.push_back(e);
  });
  LoopSettings settings;
  settings.method = Method::kNoReplan;
  RunSummary s = h.Run(settings, "Move the red block away from the cabinet.");
  EXPECT_EQ(h.model.Calls("translator"), 1);
  EXPECT_EQ(s.motion_calls, 1);
  EXPECT_FALSE(h.executor.blocked);  // the executed program moved red_block
  ASSERT_EQ(grounding.size(), 1u);
  EXPECT_EQ(grounding[0]["names"]["red bar"], "red_block");
  EXPECT_EQ(grounding[0]["names"]["the red bar"], "red_block");
  EXPECT_EQ(grounding[0]["names"]["cabinet's right handle"], "wooden_cabinet_right_handle");
}

TEST(ReplanLoop, ProgramStillInvalidAfterTwoRepairsFailsTheSubtask) {
  Harness h;
  ScriptT3(h.model);
  h.model.Queue("translator/reward_program",
                {testing::Program("minimize_l2_distance_reward(\"palm\", \"kettle\")")});
  h.model.Queue("planner/plan", {R"({"reasoning":"x","subtasks":["Open the wooden cabinet"]})"});
  LoopSettings settings;
  settings.method = Method::kNoReplan;
  RunSummary s = h.Run(settings, "Open the wooden cabinet.");
  EXPECT_FALSE(s.agent_success);
  EXPECT_EQ(h.model.Calls("translator"), 3);  // the first and two repairs
  EXPECT_EQ(s.motion_calls, 0);
  ASSERT_EQ(s.knowledge.attempts.size(), 1u);
  EXPECT_FALSE(s.knowledge.attempts[0].success);
}

TEST(ReplanLoop, HallucinatedObjectInADiagnosisIsRejected) {
  Harness h;
  ScriptT3(h.model);
  h.model.Queue("consensus/consensus",
                {R"({"answer":"A green kettle stands in front of the door.",)"
                 R"("agreeing_variants":3,"objects":["green kettle","wooden_cabinet"]})"});
  LoopSettings settings;
  settings.max_replans = 1;
  settings.max_depth = 1;
  RunSummary s = h.Run(settings);
  EXPECT_TRUE(s.knowledge.diagnoses.empty());
  ASSERT_FALSE(s.knowledge.notes.empty());
  EXPECT_NE(s.knowledge.notes.back().find("green kettle"), std::string::npos);
  // Rejected by the catalogue check, without asking the diagnosis prompt.
  for (const auto& r : h.model.Requests("verifier")) {
    EXPECT_EQ(r.system.find("diagnoses of why"), std::string::npos);
  }
}

// Calls per role for one method on the T3 story.
std::map<std::string, int> CallsFor(Method method) {
  Harness h;
  ScriptT3(h.model);
  LoopSettings settings;
  settings.method = method;
  h.Run(settings);
  return {{"plan", h.model.Calls("planner/plan")},
          {"questions", h.model.Calls("planner/questions")},
          {"perceiver", h.model.Calls("perceiver")},
          {"consensus", h.model.Calls("consensus")},
          {"translator", h.model.Calls("translator")},
          {"verifier", h.model.Calls("verifier")}};
}

TEST(ReplanLoop, EachAblationSkipsExactlyItsModule) {
  auto full = CallsFor(Method::kReplan);
  for (const auto& [role, n] : full) EXPECT_GT(n, 0) << role;

  auto no_verifier = CallsFor(Method::kNoVerifier);
  EXPECT_EQ(no_verifier["verifier"], 0);
  for (const char* role : {"plan", "questions", "perceiver", "consensus", "translator"}) {
    EXPECT_EQ(no_verifier[role], full[role]) << role;
  }

  auto no_perceiver = CallsFor(Method::kNoPerceiver);
  EXPECT_EQ(no_perceiver["perceiver"], 0);
  EXPECT_EQ(no_perceiver["consensus"], 0);
  EXPECT_EQ(no_perceiver["questions"], 0);  // nobody could answer them
  EXPECT_GT(no_perceiver["plan"], 1);       // it still replans
  EXPECT_GT(no_perceiver["verifier"], 0);

  auto no_replan = CallsFor(Method::kNoReplan);
  EXPECT_EQ(no_replan["plan"], 1);
  EXPECT_EQ(no_replan["questions"], 0);
  EXPECT_EQ(no_replan["perceiver"], 0);
  EXPECT_EQ(no_replan["consensus"], 0);
  EXPECT_GT(no_replan["verifier"], 0);
  EXPECT_GT(no_replan["translator"], 0);
}

TEST(ReplanLoop, LanguageToRewardsMakesExactlyOneTranslatorCall) {
  Harness h;
  ScriptT3(h.model);
  h.executor.blocked = false;
  h.executor.door_open = true;
  LoopSettings settings;
  settings.method = Method::kL2r;
  RunSummary s = h.Run(settings);
  EXPECT_EQ(h.model.Calls("translator"), 1);
  EXPECT_EQ(h.model.Calls("planner"), 0);
  EXPECT_EQ(h.model.Calls("perceiver"), 0);
  EXPECT_EQ(h.model.Calls("consensus"), 0);
  EXPECT_EQ(h.model.Calls("verifier"), 0);
  EXPECT_EQ(s.motion_calls, 1);
  EXPECT_TRUE(h.executor.cube_inside);
  // The translator was given the goal and the object list.
  auto r = h.model.Requests("translator")[0];
  EXPECT_EQ(LineAfter(UserText(r), "Subtask to write a program for"),
            "Place the yellow cube inside the wooden cabinet.");
  EXPECT_NE(UserText(r).find("red_block_right_side"), std::string::npos);
}

TEST(ReplanLoop, BadPlannerOutputEndsInAClearFailure) {
  Harness h;
  ScriptT3(h.model);
  h.model.Queue("planner/plan", {"I think you should open the cabinet first."});
  RunSummary s = h.Run({});
  EXPECT_FALSE(s.agent_success);
  EXPECT_EQ(s.stop_reason, "");
  EXPECT_EQ(h.model.Calls("planner/plan"), 3);  // first answer and two retries
  EXPECT_EQ(s.roles["planner"].failures, 1);
  EXPECT_EQ(s.motion_calls, 0);
}

TEST(ReplanLoop, StopFlagEndsTheRunAtTheNextEvent) {
  ScriptedModel model;
  ScriptT3(model);
  FakeExecutor executor;
  std::atomic<bool> stop{false};
  executor.on_execute = [&] { stop = true; };
  Trace trace;
  std::vector<std::string> kinds;
  trace.SetObserver([&](const nlohmann::json& e) { kinds.push_back(e["event"]); });
  RunContext run(trace, 0, &stop);
  RoleContext context(model, run);
  LlmPlanner planner(context);
  LlmPerceiver perceiver(context);
  LlmTranslator translator(context, "API DOC");
  LlmVerifier verifier(context);
  ReplanLoop loop({}, {&planner, &perceiver, &translator, &verifier}, executor, run);
  RunSummary s = loop.Run("Place the yellow cube inside the wooden cabinet.");
  EXPECT_EQ(s.stop_reason, "interrupted");
  EXPECT_EQ(s.motion_calls, 1);
  ASSERT_GE(kinds.size(), 3u);
  EXPECT_EQ(kinds[kinds.size() - 3], "motion");
  EXPECT_EQ(kinds[kinds.size() - 2], "interrupted");
  EXPECT_EQ(kinds.back(), "run_end");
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
