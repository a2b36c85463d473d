// The trace file: one JSON object per line, flushed per event, never a secret.
#include "replan/agent/trace.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fakes.h"
#include "replan/agent/llm_roles.h"
#include "replan/agent/replan_loop.h"

namespace replan {
namespace {

std::filesystem::path TempRunDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("replan-agent-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

std::vector<std::string> Lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Trace, ARunWritesOneJsonObjectPerLineAndNoKey) {
  const std::string key = "sk-proj-FAKEKEY0123456789abcdefghij";
  const auto dir = TempRunDir("run");
  {
    Trace trace(dir);
    trace.AddSecret(key);
    nlohmann::json config = {{"task", "t3"},
                             {"llm", "openai:gpt-4o"},
                             {"api_key", key},
                             {"headers", {{"Authorization", "Bearer " + key}}},
                             {"nested", {{"OPENAI_API_KEY", key}, {"seed", 3}}}};
    nlohmann::json event = WithoutSecrets(config);
    event["event"] = "config";
    trace.Write(event);

    testing::ScriptedModel model;
    // A model that echoes the key in its text must not get it into the trace either.
    model.Queue("planner/plan", {R"({"reasoning":"my key is )" + key +
                                 R"(","subtasks":["Open the wooden cabinet"]})"});
    model.Queue("translator/reward_program", {testing::Program(testing::kOpenProgram)});
    model.Queue("verifier/verdict", {R"({"accept":true,"reason":"ok"})"});
    testing::FakeExecutor executor;
    executor.blocked = false;
    RunContext run(trace);
    RoleContext context(model, run);
    LlmPlanner planner(context);
    LlmTranslator translator(context, "API DOC");
    LlmVerifier verifier(context);
    LoopSettings settings;
    settings.method = Method::kNoReplan;
    ReplanLoop loop(settings, {&planner, nullptr, &translator, &verifier}, executor, run);
    RunSummary s = loop.Run("Open the wooden cabinet.");
    EXPECT_TRUE(s.agent_success);
  }
  auto lines = Lines(dir / "trace.jsonl");
  ASSERT_GT(lines.size(), 5u);
  std::set<std::string> kinds;
  for (const auto& line : lines) {
    EXPECT_EQ(line.find(key), std::string::npos) << line;
    EXPECT_EQ(line.find("FAKEKEY"), std::string::npos) << line;
    nlohmann::json e = nlohmann::json::parse(line);  // throws on a bad line
    ASSERT_TRUE(e.is_object());
    kinds.insert(e["event"].get<std::string>());
  }
  for (const char* kind : {"config", "run_start", "plan", "role_call", "program", "motion",
                           "goal_confirmation", "run_end"}) {
    EXPECT_TRUE(kinds.count(kind)) << kind;
  }
  auto first = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(first["task"], "t3");
  EXPECT_FALSE(first.contains("api_key"));
  EXPECT_FALSE(first.contains("headers"));
  EXPECT_FALSE(first["nested"].contains("OPENAI_API_KEY"));
  // The goal confirmation's image sits beside the trace.
  bool image = false;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    image |= entry.path().extension() == ".png";
  }
  EXPECT_TRUE(image);
  std::filesystem::remove_all(dir);
}

TEST(Trace, EachEventIsOnDiskWhenWriteReturns) {
  const auto dir = TempRunDir("flush");
  Trace trace(dir);
  trace.Write({{"event", "one"}});
  EXPECT_EQ(Lines(dir / "trace.jsonl").size(), 1u);
  trace.Write({{"event", "two"}, {"text", std::string("bad utf8 \xff here")}});
  auto lines = Lines(dir / "trace.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(lines[1])["seq"], 1);
  EXPECT_EQ(trace.WriteImage("same", "a"), trace.WriteImage("same", "b"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace replan
