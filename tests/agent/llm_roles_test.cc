// The LLM roles over a scripted model: perceiver variants and consensus, the verifier's
// catalogue check, prompt templates.
#include "replan/agent/llm_roles.h"

#include <gtest/gtest.h>

#include <set>

#include "fakes.h"

namespace replan {
namespace {

using testing::FakeExecutor;
using testing::ScriptedModel;
using testing::UserText;

const char* kQuestion = "Is anything passing through the handles of the wooden cabinet?";

// One look of the fake executor: a tiny colour image.
Observation Look() { return FakeExecutor().Observe({}); }

void ScriptVariants(ScriptedModel& model) {
  model.On("perceiver/perceiver_answer", [](const ChatRequest& r) {
    std::string text = UserText(r);
    bool blind = text.find("Look carefully") != std::string::npos ||
                 text.find("precisely") != std::string::npos;
    return std::string(blind ? R"({"answer":"Nothing."})" : R"({"answer":"The red block."})");
  });
}

TEST(LlmPerceiver, SendsSixVariantsAndTheConsensusNamesTheMajority) {
  ScriptedModel model;
  ScriptVariants(model);
  model.On("consensus/consensus", [](const ChatRequest& r) {
    // A consensus that counts: the answer most variants gave.
    std::string text = UserText(r);
    size_t block = 0;
    for (size_t at = text.find("A: The red block."); at != std::string::npos;
         at = text.find("A: The red block.", at + 1)) {
      ++block;
    }
    nlohmann::json j = {{"answer", block >= 3 ? "The red block passes through the handles."
                                              : "Nothing blocks the doors."},
                        {"agreeing_variants", block >= 3 ? block : 6 - block},
                        {"objects", {"red_block"}}};
    return j.dump();
  });
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmPerceiver perceiver(context);
  FakeExecutor executor;
  PerceiverAnswer a = perceiver.Answer(kQuestion, Look(), executor.Objects());

  auto variants = model.Requests("perceiver/perceiver_answer");
  ASSERT_EQ(variants.size(), 6u);
  std::set<std::string> texts;
  for (const auto& r : variants) {
    texts.insert(UserText(r));
    EXPECT_NE(UserText(r).find(kQuestion), std::string::npos);
    ASSERT_EQ(r.messages[0].parts.size(), 2u);  // text and the image
    EXPECT_EQ(r.messages[0].parts[1].kind, ContentPart::Kind::kImage);
  }
  EXPECT_EQ(texts.size(), 6u);  // six different wordings
  EXPECT_EQ(a.variants, 6);
  EXPECT_EQ(a.variant_answers.size(), 6u);
  EXPECT_EQ(a.answer, "The red block passes through the handles.");
  EXPECT_EQ(a.agreeing_variants, 4);
  EXPECT_EQ(a.objects, std::vector<std::string>{"red_block"});
  // The consensus read all six answers and the object list.
  auto consensus = model.Requests("consensus");
  ASSERT_EQ(consensus.size(), 1u);
  EXPECT_NE(UserText(consensus[0]).find("6. Q:"), std::string::npos);
  EXPECT_NE(UserText(consensus[0]).find("red_block_right_side"), std::string::npos);
}

TEST(LlmPerceiver, FallsBackToTheMostFrequentAnswerWhenTheConsensusFails) {
  ScriptedModel model;
  ScriptVariants(model);
  model.Queue("consensus/consensus", {"no idea"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmPerceiver perceiver(context);
  PerceiverAnswer a = perceiver.Answer(kQuestion, Look(), FakeExecutor().Objects());
  EXPECT_EQ(model.Calls("consensus"), 3);
  EXPECT_EQ(a.answer, "The red block.");
  EXPECT_EQ(a.agreeing_variants, 4);
}

TEST(RoleContext, CallsWithAnImageGoToTheVisionModelAndShareTheBudget) {
  ScriptedModel text_model, vision_model;
  ScriptVariants(vision_model);
  text_model.Queue("consensus/consensus",
                   {R"({"answer":"The red block.","agreeing_variants":4,"objects":["red_block"]})"});
  Trace trace;
  RunContext run(trace, 7);
  RoleContext context(text_model, run);
  context.SetVisionModel(vision_model);
  LlmPerceiver perceiver(context);
  PerceiverAnswer a = perceiver.Answer(kQuestion, Look(), FakeExecutor().Objects());
  EXPECT_EQ(a.agreeing_variants, 4);
  EXPECT_EQ(vision_model.Calls("perceiver"), 6);
  EXPECT_EQ(text_model.Calls("perceiver"), 0);
  EXPECT_EQ(text_model.Calls("consensus"), 1);  // the consensus reads text only
  EXPECT_EQ(run.role_calls(), 7);
  EXPECT_THROW(perceiver.Answer(kQuestion, Look(), FakeExecutor().Objects()), LoopStopped);
}

TEST(LlmVerifier, RejectsADiagnosisNamingObjectsTheSceneLacksWithoutAskingTheModel) {
  ScriptedModel model;
  model.Queue("verifier/verdict", {R"({"accept":true,"reason":"consistent"})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmVerifier verifier(context);
  const auto objects = FakeExecutor().Objects();

  Diagnosis bad;
  bad.subtask = "Open the wooden cabinet";
  bad.answers.push_back({kQuestion, "A blue kettle blocks the door.", 4, 6, {"blue kettle"}, {}, {}});
  Verdict v = verifier.CheckDiagnosis(bad, objects);
  EXPECT_FALSE(v.accept);
  EXPECT_NE(v.reason.find("blue kettle"), std::string::npos);
  EXPECT_NE(v.reason.find("red_block"), std::string::npos);  // lists what the scene has
  EXPECT_EQ(model.Calls("verifier"), 0);

  Diagnosis good = bad;
  good.answers[0].objects = {"the red block", "red_block_right_side", "Wooden Cabinet",
                             "handles", "yellow cube"};
  v = verifier.CheckDiagnosis(good, objects);
  EXPECT_TRUE(v.accept) << v.reason;
  EXPECT_EQ(model.Calls("verifier"), 1);
}

TEST(UnknownObjects, GroundsColourCategoryAndPartNames) {
  const auto objects = FakeExecutor().Objects();
  EXPECT_TRUE(UnknownObjects({"red block", "the cube", "palm", "wooden_cabinet_inside"}, objects)
                  .empty());
  EXPECT_EQ(UnknownObjects({"green apple", "red block"}, objects),
            std::vector<std::string>{"green apple"});
}

TEST(LlmTranslator, EmbedsTheApiAndTheSceneNames) {
  ScriptedModel model;
  model.Queue("translator/reward_program", {testing::Program(testing::kOpenProgram)});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmTranslator translator(context);  // reads docs/reward-api.md
  std::string program =
      translator.Program({"Open the wooden cabinet", "Open it", FakeExecutor().Objects(), "", "", {}});
  EXPECT_EQ(program, testing::kOpenProgram);
  auto r = model.Requests("translator")[0];
  EXPECT_NE(r.system.find("set_joint_fraction_reward(joint, fraction"), std::string::npos);
  EXPECT_EQ(r.system.find("For humans"), std::string::npos);
  EXPECT_NE(UserText(r).find("wooden_cabinet_right_handle"), std::string::npos);
  ASSERT_TRUE(r.json_schema.has_value());
  EXPECT_EQ(r.json_schema->schema["required"], nlohmann::json({"program", "reasoning"}));
}

// Names the model wrote in its own words are grounded inside the translator, so the program the
// loop gets parses at once, without a repair call.
TEST(LlmTranslator, GroundsNamesInTheModelsOwnWordsSoNoRepairIsNeeded) {
  ScriptedModel model;
  model.Queue("translator/reward_program",
              {testing::Program("minimize_l2_distance_reward(\"palm\", \"the red bar\")\n"
                                "maximize_l2_distance_reward(\"red bar\", \"cabinet's right "
                                "handle\", primary_reward=True)")});
  Trace trace;
  std::vector<nlohmann::json> grounding;
  trace.SetObserver([&](const nlohmann::json& e) {
    if (e["event"] == "grounding") grounding.push_back(e);
  });
  RunContext run(trace);
  RoleContext context(model, run);
  LlmTranslator translator(context, "API DOC");
  const ProgramNames names = FakeExecutor().Names();
  TranslatorInput input{"Move the red bar away", "goal", FakeExecutor().Objects(), "", "", {}};
  input.valid_names = names.points;
  input.valid_names.insert(input.valid_names.end(), names.articulations.begin(),
                           names.articulations.end());
  input.valid_names.insert(input.valid_names.end(), names.objects.begin(), names.objects.end());
  const std::string program = translator.Program(input);
  EXPECT_EQ(program,
            "minimize_l2_distance_reward(\"palm\", \"red_block\")\n"
            "maximize_l2_distance_reward(\"red_block\", \"wooden_cabinet_right_handle\", "
            "primary_reward=True)");
  ParseResult parsed = ParseRewardProgram(program, names);
  ASSERT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
  EXPECT_EQ(parsed.program().terms[parsed.program().primary_index].a, "red_block");
  EXPECT_EQ(model.Calls("translator"), 1);
  ASSERT_EQ(grounding.size(), 1u);
  EXPECT_EQ(grounding[0]["subtask"], "Move the red bar away");
  EXPECT_EQ(grounding[0]["names"]["the red bar"], "red_block");
  EXPECT_EQ(grounding[0]["names"]["red bar"], "red_block");
  EXPECT_EQ(grounding[0]["names"]["cabinet's right handle"], "wooden_cabinet_right_handle");
}

TEST(LlmTranslator, ARepairShowsTheModelItsRejectedProgramAndTheError) {
  ScriptedModel model;
  model.Queue("translator/reward_program", {testing::Program(testing::kOpenProgram)});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmTranslator translator(context, "API DOC");
  const std::string bad = "minimize_l2_distance_reward(\"palm\", \"wooden_cabinet_handel\")";
  const std::string error = "line 1, column 38: unknown point 'wooden_cabinet_handel'";
  TranslatorInput input{"Open the wooden cabinet", "goal", FakeExecutor().Objects(), "", "", {}};
  translator.Program(input);
  input.previous_program = bad;
  input.previous_error = error;
  translator.Program(input);
  auto requests = model.Requests("translator");
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_EQ(UserText(requests[0]).find("wooden_cabinet_handel"), std::string::npos);
  EXPECT_NE(UserText(requests[1]).find(bad), std::string::npos);
  EXPECT_NE(UserText(requests[1]).find(error), std::string::npos);
}

TEST(LlmPlanner, PlansWithTheAttemptsAndDiagnosesInThePrompt) {
  ScriptedModel model;
  model.Queue("planner/plan",
              {R"({"reasoning":"x","subtasks":["Move the red block away","Open the cabinet"]})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmPlanner planner(context);
  Knowledge k;
  k.goal = "Open the wooden cabinet.";
  k.objects = FakeExecutor().Objects();
  k.attempts.push_back({"Open the wooden cabinet", 0, false, "timeout after 2 attempts"});
  Diagnosis d;
  d.subtask = "Open the wooden cabinet";
  d.after_attempts = 1;
  d.answers.push_back({kQuestion, "The red block passes through both door handles.", 4, 6,
                       {"red_block"}, {}, {}});
  k.diagnoses.push_back(d);
  EXPECT_EQ(planner.Plan("Open the wooden cabinet", k),
            (std::vector<std::string>{"Move the red block away", "Open the cabinet"}));
  auto requests = model.Requests("planner/plan");
  ASSERT_EQ(requests.size(), 1u);
  const std::string text = UserText(requests[0]);
  EXPECT_NE(text.find("The red block passes through both door handles."), std::string::npos);
  EXPECT_NE(text.find("timeout after 2 attempts"), std::string::npos);
}

TEST(RoleContext, RetriesWithTheErrorThenFailsWithoutThrowing) {
  ScriptedModel model;
  model.Queue("planner/plan", {R"({"subtasks":[]})", R"({"reasoning":"x","subtasks":[""]})",
                               R"({"reasoning":"x","subtasks":["Open the wooden cabinet"]})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmPlanner planner(context);
  Knowledge k;
  k.goal = "Open the wooden cabinet.";
  EXPECT_EQ(planner.Plan(k.goal, k), std::vector<std::string>{"Open the wooden cabinet"});
  auto requests = model.Requests("planner/plan");
  ASSERT_EQ(requests.size(), 3u);
  // The retry carries the bad answer and says what was wrong with it.
  ASSERT_EQ(requests[1].messages.size(), 3u);
  EXPECT_NE(requests[1].messages[2].parts[0].text.find("schema"), std::string::npos);

  ScriptedModel prose;  // never JSON: the first answer and two retries, then an empty plan
  prose.Queue("planner/plan", {"I think you should open the cabinet first."});
  RunContext prose_run(trace);
  RoleContext prose_context(prose, prose_run);
  LlmPlanner prose_planner(prose_context);
  EXPECT_TRUE(prose_planner.Plan(k.goal, k).empty());
  EXPECT_EQ(prose.Calls("planner/plan"), 3);
  EXPECT_EQ(prose_run.stats()["planner"].failures, 1);

  ScriptedModel broken;  // no script at all: every call throws ChatError
  RunContext broken_run(trace);
  RoleContext broken_context(broken, broken_run);
  LlmPlanner broken_planner(broken_context);
  EXPECT_TRUE(broken_planner.Plan(k.goal, k).empty());
  EXPECT_EQ(broken_run.stats()["planner"].failures, 1);
}

TEST(Prompts, EveryTemplateFillsWithoutLeftoverPlaceholders) {
  for (const char* name : {"planner", "planner_why_failed", "perceiver_objects",
                           "perceiver_question", "perceiver_consensus", "translator",
                           "verifier_plan", "verifier_program", "verifier_diagnosis",
                           "verifier_goal"}) {
    PromptTemplate t = LoadPrompt(name);
    EXPECT_FALSE(t.system.empty()) << name;
    EXPECT_FALSE(t.user.empty()) << name;
    EXPECT_NE(t.user.find("JSON"), std::string::npos) << name;
  }
  EXPECT_THROW(FillPrompt("{{missing}}", {}, "x.md"), std::logic_error);
  EXPECT_EQ(FillPrompt("a {{b}} c", {{"b", "{{d}}"}}, "x.md"), "a {{d}} c");
}

}  // namespace
}  // namespace replan
