// The LLM roles over a scripted model: perceiver variants and consensus, the verifier's
// catalogue check, prompt templates.
#include "replan/agent/llm_roles.h"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "fakes.h"

namespace replan {
namespace {

using testing::FakeExecutor;
using testing::ScriptedModel;
using testing::UserText;

const char* kQuestion = "Is anything passing through the handles of the wooden cabinet?";

// Every template in prompts/.
const char* kTemplates[] = {"planner",           "planner_why_failed", "perceiver_objects",
                            "perceiver_question", "perceiver_consensus", "perceiver_variants",
                            "translator",        "verifier_plan",      "verifier_program",
                            "verifier_diagnosis", "verifier_goal"};

// One look of the fake executor: a tiny colour image.
Observation Look() { return FakeExecutor().Observe({}); }

void ScriptVariants(ScriptedModel& model) {
  model.On("perceiver/perceiver_answer", [](const ChatRequest& r) {
    std::string text = UserText(r);
    bool blind = text.find("Look carefully") != std::string::npos ||
                 text.find("say exactly where") != std::string::npos;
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

TEST(LlmPerceiver, ShowsWhereTheFailedMotionEndedAsASecondPicture) {
  ScriptedModel model;
  ScriptVariants(model);
  model.Queue("consensus/consensus",
              {R"({"answer":"The red block.","agreeing_variants":4,"objects":["red_block"]})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmPerceiver perceiver(context);
  EXPECT_TRUE(perceiver.Wants().motion_end);
  FakeExecutor executor;
  executor.executed = 1;  // a motion has run
  ObservationRequest request;
  request.motion_end = true;
  perceiver.Answer(kQuestion, executor.Observe(request), executor.Objects());
  auto variants = model.Requests("perceiver/perceiver_answer");
  ASSERT_EQ(variants.size(), 6u);
  for (const auto& r : variants) {
    ASSERT_EQ(r.messages[0].parts.size(), 3u);  // text, now, where the motion ended
    EXPECT_EQ(r.messages[0].parts[2].kind, ContentPart::Kind::kImage);
    EXPECT_NE(r.messages[0].parts[1].image_bytes, r.messages[0].parts[2].image_bytes);
    EXPECT_NE(UserText(r).find("the second shows the moment the failed motion ended"),
              std::string::npos);
    // The arm drew back but may still be in the first picture: the text must not say otherwise.
    EXPECT_EQ(UserText(r).find("out of the camera"), std::string::npos);
  }
  // Without that view: one picture, said so.
  perceiver.Answer(kQuestion, Look(), executor.Objects());
  auto again = model.Requests("perceiver/perceiver_answer");
  ASSERT_EQ(again.size(), 12u);
  EXPECT_EQ(again[6].messages[0].parts.size(), 2u);
  EXPECT_NE(UserText(again[6]).find("The picture shows the scene now."), std::string::npos);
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
  model.Queue("verifier/diagnosis_verdict", {R"({"verdict":"consistent","reason":"fits"})"});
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
      translator.Program({"Open the wooden cabinet", "Open it", FakeExecutor().Objects(), "", "", {}, {}, ""});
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
  TranslatorInput input{"Move the red bar away", "goal", FakeExecutor().Objects(), "", "", {}, {}, ""};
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
  TranslatorInput input{"Open the wooden cabinet", "goal", FakeExecutor().Objects(), "", "", {}, {}, ""};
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
  k.attempts.push_back({"Open the wooden cabinet", 0, false, "timeout after 2 attempts", ""});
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
  for (const char* name : kTemplates) {
    if (std::string(name) == "perceiver_variants") continue;  // wordings, not a chat prompt
    PromptTemplate t = LoadPrompt(name);
    EXPECT_FALSE(t.system.empty()) << name;
    EXPECT_FALSE(t.user.empty()) << name;
    EXPECT_NE(t.user.find("JSON"), std::string::npos) << name;
  }
  EXPECT_THROW(FillPrompt("{{missing}}", {}, "x.md"), std::logic_error);
  EXPECT_EQ(FillPrompt("a {{b}} c", {{"b", "{{d}}"}}, "x.md"), "a {{d}} c");
}


// ---- the prompts as a model gets them ----


// The scene instance names of the benchmark's catalogues that are more than a plain noun
// ("wooden_cabinet", not "crate"), each also as words ("wooden cabinet").
std::vector<std::string> BenchmarkInstanceNames() {
  std::vector<std::string> names;
  namespace fs = std::filesystem;
  for (const auto& entry : fs::directory_iterator(fs::path(REPLAN_SOURCE_DIR) / "scenes")) {
    const fs::path catalogue = entry.path() / "catalogue.yaml";
    if (!fs::exists(catalogue)) continue;
    for (const auto& o : YAML::LoadFile(catalogue.string())["objects"]) {
      std::string name = o["name"].as<std::string>();
      if (name.find('_') == std::string::npos) continue;
      names.push_back(name);
      std::replace(name.begin(), name.end(), '_', ' ');
      names.push_back(name);
    }
  }
  return names;
}

// Everything of the prompts that is sent: each template's system and user text, and the reward
// API text the translator embeds.
std::map<std::string, std::string> SentPromptTexts() {
  std::map<std::string, std::string> texts;
  for (const char* name : kTemplates) {
    PromptTemplate p = LoadPrompt(name);
    texts[p.file] = p.system + "\n" + p.user;
  }
  texts["docs/reward-api.md (as sent)"] = ReadRewardApiDoc();
  return texts;
}

TEST(Prompts, NoPromptNamesABenchmarkTaskOrOneOfItsSceneObjects) {
  const auto names = BenchmarkInstanceNames();
  ASSERT_GE(names.size(), 16u);
  const std::regex task_id(R"(\b[tT][1-8]\b)");
  // The scenes have a floor and furniture; a prompt that speaks of "the table" misleads.
  const std::regex table(R"(\btables?\b)", std::regex::icase);
  for (const auto& [file, text] : SentPromptTexts()) {
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const auto& name : names) {
      EXPECT_FALSE(std::regex_search(lower, std::regex("\\b" + name + "\\b")))
          << file << " names the benchmark's scene object '" << name << "'";
    }
    EXPECT_FALSE(std::regex_search(text, task_id)) << file << " names a benchmark task";
    EXPECT_FALSE(std::regex_search(text, table)) << file << " speaks of a table";
  }
}

TEST(Prompts, ThePerceiverIsToldWhatTheRobotLooksLikeSoItIsNotListed) {
  for (const char* name : {"perceiver_objects", "perceiver_question", "perceiver_consensus",
                           "verifier_goal"}) {
    PromptTemplate p = LoadPrompt(name);
    EXPECT_NE(p.system.find("white and dark grey arm with a two-finger gripper"),
              std::string::npos)
        << name;
  }
  EXPECT_NE(LoadPrompt("perceiver_objects").user.find("list the robot, the floor or the walls"), std::string::npos);
}

TEST(Prompts, NoVariantAsksForMoreThanTheAnswerFormatAllows) {
  // A wording that asks to "describe ... then answer" fought an answer of "one or two sentences".
  PromptTemplate variants = LoadPrompt("perceiver_variants");
  EXPECT_EQ(variants.user.find("Describe"), std::string::npos);
  EXPECT_NE(LoadPrompt("perceiver_question").user.find("what you see that decides it"),
            std::string::npos);
  // "Answer briefly" fought the format's "one to three sentences: what you see ..., then the answer".
  EXPECT_EQ(variants.user.find("briefly"), std::string::npos);
  // The consensus says whether a part counts as an object: its object is named.
  EXPECT_NE(LoadPrompt("perceiver_consensus").user.find("for a part"), std::string::npos);
}

TEST(Prompts, ThePlannerMakesSubtasksThatEndInACheckableStateNotAGraspAlone) {
  // A subtask "Grasp the cube" has no end state a reward term can mark as done; the controller
  // grasps on its way when a subtask carries the object.
  const PromptTemplate planner = LoadPrompt("planner");
  EXPECT_NE(planner.system.find("must end in a state that can be\nchecked"), std::string::npos);
  EXPECT_NE(planner.system.find("Grasping is\nnot a subtask of its own"), std::string::npos);
}

TEST(Prompts, TheFailurePromptNamesALockWorkedFromElsewhere) {
  // A lock worked by a lever or a weight on a sensor shows nothing at the door it holds.
  const PromptTemplate why = LoadPrompt("planner_why_failed");
  EXPECT_NE(why.system.find("a mechanism worked from elsewhere in the scene"), std::string::npos);
  EXPECT_NE(why.system.find("a weight on a sensor pad"), std::string::npos);
}

TEST(LlmTranslator, TheApiDefinesZeroAndOneOfEveryArticulationByItsClosedAndOpenValues) {
  const std::string api = ReadRewardApiDoc();
  const size_t fn = api.find("### `set_joint_fraction_reward(");
  ASSERT_NE(fn, std::string::npos);
  const std::string section = api.substr(fn, api.find("###", fn + 3) - fn);
  for (const char* words : {"For every articulation", "declares as its\n  closed one",
                            "declares as open", "a lever, switch or button is at rest at 0",
                            "(pulled, pushed, turned on", "To open or to move something all the way, use 1"}) {
    EXPECT_NE(section.find(words), std::string::npos) << words;
  }
}

// A retried subtask: the translator is shown the program that failed for it and what the motion
// controller reported, with the history since.
TEST(LlmTranslator, ARetriedSubtaskShowsTheProgramThatFailedAndTheHistory) {
  ScriptedModel model;
  model.Queue("translator/reward_program", {testing::Program(testing::kOpenProgram)});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmTranslator translator(context, "API DOC");
  TranslatorInput input{"Open the wooden cabinet", "goal", FakeExecutor().Objects(), "", "", {}, {}, ""};
  input.tried = {{"Open the wooden cabinet", 0, false, "timeout after 2 attempts; touched red_block",
                  testing::kOpenProgram}};
  input.history = "- note: the red block was moved away\n";
  translator.Program(input);
  const std::string text = UserText(model.Requests("translator")[0]);
  EXPECT_NE(text.find(std::string("1. program:\n") + testing::kOpenProgram), std::string::npos);
  EXPECT_NE(text.find("result: FAILED: timeout after 2 attempts; touched red_block"),
            std::string::npos);
  EXPECT_NE(text.find("the red block was moved away"), std::string::npos);
  EXPECT_NE(model.Requests("translator")[0].system.find("do not write it again unchanged"),
            std::string::npos);
}

Knowledge AfterAFailedOpening() {
  Knowledge k;
  k.goal = "Place the yellow cube inside the wooden cabinet.";
  k.objects = FakeExecutor().Objects();
  k.seen_objects = {"wooden cabinet", "yellow cube", "white rectangular block"};
  k.attempts.push_back({"Open the wooden cabinet", 0, false,
                        "timeout after 2 attempts; touched red_block", testing::kOpenProgram});
  return k;
}

TEST(LlmVerifier, ThePlanCheckSeesWhatTheCameraShowsWithUnknownNamesMarked) {
  ScriptedModel model;
  model.Queue("verifier/verdict", {R"({"accept":true,"reason":"ok"})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmVerifier verifier(context);
  verifier.CheckPlan("Open the wooden cabinet", {"Open the wooden cabinet"}, AfterAFailedOpening());
  const std::string text = UserText(model.Requests("verifier")[0]);
  EXPECT_NE(text.find("Objects the camera shows: wooden cabinet, yellow cube, white rectangular "
                      "block (matches no object in the list)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("timeout after 2 attempts"), std::string::npos);
}

TEST(LlmVerifier, TheProgramCheckSeesTheValidNamesAndWhatFailedBefore) {
  ScriptedModel model;
  model.Queue("verifier/verdict", {R"({"accept":false,"reason":"the same program failed"})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmVerifier verifier(context);
  Verdict v = verifier.CheckProgram("Open the wooden cabinet", testing::kOpenProgram,
                                    AfterAFailedOpening());
  EXPECT_FALSE(v.accept);
  const std::string text = UserText(model.Requests("verifier")[0]);
  EXPECT_NE(text.find("wooden_cabinet_right_door"), std::string::npos);  // the valid names
  EXPECT_NE(text.find("red_block_right_side"), std::string::npos);
  EXPECT_NE(text.find("Programs run before for this subtask:\n1. program:"), std::string::npos);
  EXPECT_NE(text.find("- attempt (depth 0): \"Open the wooden cabinet\" FAILED"),
            std::string::npos);
}

Diagnosis AnsweredDiagnosis() {
  Diagnosis d;
  d.subtask = "Open the wooden cabinet";
  d.motion_report = "timeout after 2 attempts; primary cost 1.000 -> 0.900; touched red_block";
  d.answers.push_back({kQuestion, "Nothing passes through the handles.", 4, 6, {"wooden_cabinet"},
                       {}, {}});
  return d;
}

TEST(LlmVerifier, TheDiagnosisCheckSeesTheMotionReportAndMayFindItInconclusive) {
  ScriptedModel model;
  model.Queue("verifier/diagnosis_verdict",
              {R"({"verdict":"inconclusive","reason":"it only rules out the handles"})",
               R"({"verdict":"rejected","reason":"contradicts the report"})",
               R"({"verdict":"consistent","reason":"fits"})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmVerifier verifier(context);
  const auto objects = FakeExecutor().Objects();
  Verdict v = verifier.CheckDiagnosis(AnsweredDiagnosis(), objects);
  EXPECT_TRUE(v.accept);
  EXPECT_TRUE(v.inconclusive);
  EXPECT_EQ(v.reason, "it only rules out the handles");
  const auto request = model.Requests("verifier")[0];
  EXPECT_NE(UserText(request).find("What the motion controller reported: timeout after 2 "
                                   "attempts; primary cost 1.000 -> 0.900; touched red_block"),
            std::string::npos);
  EXPECT_EQ(request.json_schema->schema["properties"]["verdict"]["enum"],
            nlohmann::json({"consistent", "inconclusive", "rejected"}));
  v = verifier.CheckDiagnosis(AnsweredDiagnosis(), objects);
  EXPECT_FALSE(v.accept);
  EXPECT_FALSE(v.inconclusive);
  v = verifier.CheckDiagnosis(AnsweredDiagnosis(), objects);
  EXPECT_TRUE(v.accept);
  EXPECT_FALSE(v.inconclusive);
}

TEST(LlmPlanner, AnInconclusiveDiagnosisIsMarkedAndThePlannerToldToTryTheLikeliestCause) {
  ScriptedModel model;
  model.Queue("planner/plan", {R"({"reasoning":"x","subtasks":["Open the wooden cabinet"]})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmPlanner planner(context);
  Knowledge k = AfterAFailedOpening();
  Diagnosis d = AnsweredDiagnosis();
  d.inconclusive = true;
  d.reason = "it only rules out the handles; a lock is likeliest";
  d.after_attempts = 1;
  k.diagnoses.push_back(d);
  planner.Plan("Open the wooden cabinet", k);
  const auto request = model.Requests("planner/plan")[0];
  EXPECT_NE(UserText(request).find("is inconclusive (it names no single cause): it only rules "
                                   "out the handles; a lock is likeliest"),
            std::string::npos);
  EXPECT_NE(request.system.find("If it is marked inconclusive"), std::string::npos);
  EXPECT_NE(request.system.find("pick the likeliest cause"), std::string::npos);
  // The camera's first look is shown as such, its unknown names marked.
  EXPECT_NE(UserText(request).find("white rectangular block (matches no object in the list)"),
            std::string::npos);
  EXPECT_NE(request.system.find("may list part of the robot itself"), std::string::npos);
}

TEST(LlmVerifier, AnEarlyGoalCheckSaysThePlanIsUnfinishedAndWithoutAnAnswerKeepsItGoing) {
  ScriptedModel model;
  model.Queue("verifier/verdict", {R"({"accept":true,"reason":"the cube is inside"})"});
  Trace trace;
  RunContext run(trace);
  RoleContext context(model, run);
  LlmVerifier verifier(context);
  EXPECT_TRUE(verifier.ConfirmsGoalEarly());
  Verdict v = verifier.ConfirmGoalEarly("Place the yellow cube inside the wooden cabinet.", Look());
  EXPECT_TRUE(v.accept);
  auto request = model.Requests("verifier")[0];
  EXPECT_NE(UserText(request).find("partway through its plan"), std::string::npos);
  ASSERT_EQ(request.messages[0].parts.size(), 2u);  // with the image
  verifier.ConfirmGoal("Place the yellow cube inside the wooden cabinet.", Look());
  EXPECT_NE(UserText(model.Requests("verifier")[1]).find("carried out its whole plan"),
            std::string::npos);

  ScriptedModel prose;
  prose.Queue("verifier/verdict", {"It looks done to me."});
  RunContext prose_run(trace);
  RoleContext prose_context(prose, prose_run);
  LlmVerifier prose_verifier(prose_context);
  EXPECT_FALSE(prose_verifier.ConfirmGoalEarly("goal", Look()).accept);
  EXPECT_TRUE(prose_verifier.ConfirmGoal("goal", Look()).accept);  // degrades to no-verifier
}

}  // namespace
}  // namespace replan
