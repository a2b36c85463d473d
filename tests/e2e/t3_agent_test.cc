// The RePLan agent end to end on T3 in real physics: the roles talk to a scripted model behind
// the loopback HTTP server (OpenAI-compatible wire format), the executor is the task's World with
// the MPC, the perceiver gets images rendered from the scene camera. Opening the door fails
// because the red block jams the handles (plain physics), the six perceiver variants and the
// consensus name the block, the planner replans, the block is removed, the door opened and the
// cube placed; the task's own predicate decides success.
//
// Seed 2 (seed 0 tells the same story and succeeds as well; the test runs one seed, ~7 min).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../llm/fake_server.h"
#include "replan/agent/llm_roles.h"
#include "replan/agent/replan_loop.h"
#include "replan/agent/world_executor.h"
#include "replan/bench/solution.h"
#include "replan/bench/task.h"
#include "replan/llm/factory.h"

namespace replan {
namespace {

using testing::FakeServer;
using testing::Received;
using testing::Reply;

// What a request asks: its schema name, its user text and whether it carries an image.
struct Asked {
  std::string schema;
  std::string text;
  std::string image_url;
};

Asked Read(const Received& r) {
  Asked a;
  nlohmann::json body = r.Json();
  if (body.contains("response_format") && body["response_format"].contains("json_schema")) {
    a.schema = body["response_format"]["json_schema"]["name"];
  }
  for (const auto& m : body["messages"]) {
    if (m["role"] != "user") continue;
    if (m["content"].is_string()) {
      a.text += m["content"].get<std::string>();
      continue;
    }
    for (const auto& part : m["content"]) {
      if (part["type"] == "text") a.text += part["text"].get<std::string>();
      if (part["type"] == "image_url") a.image_url = part["image_url"]["url"];
    }
  }
  return a;
}

std::string LineAfter(const std::string& text, const std::string& label) {
  size_t at = text.find(label + ": ");
  if (at == std::string::npos) return "";
  at += label.size() + 2;
  return text.substr(at, text.find('\n', at) - at);
}

// The programs the scripted translator writes: the task's reference solution, so this test
// exercises the same programs the motion suite measures.
std::map<std::string, std::string> ReferencePrograms() {
  Task task = LoadTask("t3");
  std::map<std::string, std::string> programs;
  for (const auto& step : LoadSolutionOf("t3").steps) programs[step.name] = step.program;
  return programs;
}

// A model that plans "open, then place"; when asked why opening failed it asks whether anything
// is in the handles; the perceiver sees the red block in four of six wordings.
std::string Answer(const Asked& a, const std::map<std::string, std::string>& programs) {
  if (a.schema == "plan") {
    if (LineAfter(a.text, "Task to plan now").find("Open") == 0) {
      return R"({"reasoning":"the block jams the doors","subtasks":)"
             R"(["Remove the red block from the cabinet handles","Open the wooden cabinet"]})";
    }
    return R"({"reasoning":"door first","subtasks":["Open the wooden cabinet",)"
           R"("Place the yellow cube inside the wooden cabinet"]})";
  }
  if (a.schema == "questions") {
    return R"({"questions":["Is anything passing through the handles of the wooden cabinet?"]})";
  }
  if (a.schema == "objects") {
    return R"({"objects":["wooden cabinet","yellow cube","red bar"]})";
  }
  if (a.schema == "perceiver_answer") {
    const bool blind = a.text.find("Look carefully") != std::string::npos ||
                       a.text.find("how the objects touch") != std::string::npos;
    return blind ? R"({"answer":"No, nothing is in the handles."})"
                 : R"({"answer":"Yes, the red block passes through both handles."})";
  }
  if (a.schema == "consensus") {
    return R"({"answer":"The red block passes through both door handles and jams them.",)"
           R"("agreeing_variants":4,"objects":["red_block","wooden_cabinet"]})";
  }
  if (a.schema == "reward_program") {
    const std::string subtask = LineAfter(a.text, "Subtask to write a program for");
    std::string step = "open the right door";
    if (subtask.find("red block") != std::string::npos) step = "remove the red block";
    if (subtask.find("cube") != std::string::npos) step = "place the cube inside";
    return nlohmann::json{{"reasoning", "scripted"}, {"program", programs.at(step)}}.dump();
  }
  if (a.schema == "verdict" && a.text.find("partway through its plan") != std::string::npos) {
    // Asked before the plan ended: the cube is not inside until the last subtask.
    return R"({"accept":false,"reason":"the cube is not inside yet"})";
  }
  if (a.schema == "verdict") return R"({"accept":true,"reason":"consistent"})";
  if (a.schema == "diagnosis_verdict") return R"({"verdict":"consistent","reason":"fits"})";
  return "{}";
}

TEST(T3AgentInRealPhysics, ReplansAroundTheJammedDoorAndPlacesTheCube) {
  const auto programs = ReferencePrograms();
  FakeServer server;
  server.SetHandler([&](const Received& r) {
    return Reply(200, testing::OpenAiAnswer(Answer(Read(r), programs)));
  });
  ChatModelOptions options;
  options.timeout_s = 30;
  auto model = MakeChatModel("openai:scripted@" + server.Url() + "/v1", options);

  const std::filesystem::path run_dir =
      std::filesystem::temp_directory_path() / "replan-e2e-t3";
  std::filesystem::remove_all(run_dir);
  Trace trace(run_dir);
  RunContext run(trace, 300);
  RoleContext context(*model, run);
  LlmPlanner planner(context);
  LlmPerceiver perceiver(context);
  LlmTranslator translator(context);
  LlmVerifier verifier(context);

  Task task = LoadTask("t3");
  WorldExecutorSettings settings;
  settings.image_width = 320;
  settings.image_height = 240;
  WorldExecutor executor(task, 2, settings);
  ReplanLoop loop({}, {&planner, &perceiver, &translator, &verifier}, executor, run);
  RunSummary s = loop.Run(task.instruction);

  EXPECT_TRUE(executor.TaskSucceeded());  // the task's predicate: the cube is inside
  EXPECT_TRUE(s.agent_success);
  EXPECT_EQ(s.replans, 1);
  ASSERT_GE(s.knowledge.attempts.size(), 4u);
  EXPECT_FALSE(s.knowledge.attempts[0].success);  // the jammed door
  EXPECT_EQ(s.knowledge.attempts[1].subtask, "Remove the red block from the cabinet handles");
  EXPECT_TRUE(s.knowledge.attempts[1].success);
  EXPECT_TRUE(s.knowledge.attempts[2].success);  // the door, once the block is out
  ASSERT_EQ(s.knowledge.diagnoses.size(), 1u);
  EXPECT_EQ(s.knowledge.diagnoses[0].answers.at(0).agreeing_variants, 4);

  // Six variants went over HTTP, each with a rendered PNG of the scene camera.
  int variants = 0;
  for (const auto& r : server.Requests()) {
    Asked a = Read(r);
    if (a.schema != "perceiver_answer") continue;
    ++variants;
    EXPECT_EQ(a.image_url.rfind("data:image/png;base64,iVBOR", 0), 0u);
    EXPECT_GT(a.image_url.size(), 2000u);  // a real image, not a placeholder
  }
  EXPECT_EQ(variants, 6);

  // The trace is readable line by line and holds every motion result.
  std::ifstream in(run_dir / "trace.jsonl");
  int motions = 0;
  for (std::string line; std::getline(in, line);) {
    nlohmann::json e = nlohmann::json::parse(line);
    if (e["event"] == "motion") ++motions;
  }
  EXPECT_EQ(motions, s.motion_calls);
}

}  // namespace
}  // namespace replan
