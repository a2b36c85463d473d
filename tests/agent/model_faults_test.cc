// The loop with the language-model roles talking to a real model client over loopback, when the
// model fails: an outage ends the run with its own stop reason and the last error, a stop
// (Ctrl-C) ends a call under way at once, the client's HTTP retries count in the model-call
// budget, and a huge answer does not make the trace huge.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "../llm/fake_server.h"
#include "../llm/raw_server.h"
#include "fakes.h"
#include "replan/agent/llm_roles.h"
#include "replan/agent/replan_loop.h"
#include "replan/llm/factory.h"

namespace replan {
namespace {

using nlohmann::json;
using testing::FakeExecutor;
using testing::FakeServer;
using testing::RawConnection;
using testing::RawServer;
using testing::Reply;

constexpr const char* kGoal = "Place the yellow cube inside the wooden cabinet.";

ChatModelOptions Quick(const std::atomic<bool>* stop = nullptr) {
  ChatModelOptions options;
  options.retry.initial_backoff_s = 0.02;
  options.retry.max_backoff_s = 0.05;
  options.retry.max_retries = 1;
  options.timeout_s = 30;
  options.stop = stop;
  return options;
}

// The four language-model roles over `model`, the fake cabinet and every event of the run.
struct LlmRun {
  LlmRun(ChatModel& model, int max_calls = 0, const std::atomic<bool>* stop = nullptr)
      : run(trace, max_calls, stop), context(model, run) {
    trace.SetObserver([this](const json& e) { events.push_back(e); });
  }
  RunSummary Run() {
    ReplanLoop loop({}, {&planner, &perceiver, &translator, &verifier}, executor, run);
    return loop.Run(kGoal);
  }
  std::vector<json> Of(const std::string& kind) const {
    std::vector<json> out;
    for (const auto& e : events) {
      if (e["event"] == kind) out.push_back(e);
    }
    return out;
  }

  Trace trace;
  RunContext run;
  RoleContext context;
  LlmPlanner planner{context};
  LlmPerceiver perceiver{context};
  LlmTranslator translator{context};
  LlmVerifier verifier{context};
  FakeExecutor executor;
  std::vector<json> events;
};

TEST(ModelFaults, AModelThatCannotBeReachedEndsTheRunWithItsOwnReasonAndTheLastError) {
  FakeServer server;
  server.SetDefault({503, R"({"error":{"message":"upstream overloaded","type":"server_error"}})"});
  auto model = MakeChatModel("openai:m@" + server.Url() + "/v1", Quick());
  LlmRun r(*model);
  RunSummary s = r.Run();
  EXPECT_EQ(s.stop_reason, kModelUnreachable);
  EXPECT_NE(s.model_error.find("HTTP 503"), std::string::npos) << s.model_error;
  EXPECT_NE(s.model_error.find("upstream overloaded"), std::string::npos) << s.model_error;
  EXPECT_EQ(server.Count(), 2u);  // the first call and its one retry, then the run stopped
  EXPECT_TRUE(r.Of("no_plan").empty());
  ASSERT_GE(r.events.size(), 2u);
  const json& stop = r.events[r.events.size() - 2];
  EXPECT_EQ(stop["event"], "model_unreachable");
  EXPECT_EQ(stop["error"], s.model_error);
  const json& end = r.events.back();
  EXPECT_EQ(end["event"], "run_end");
  EXPECT_EQ(end["stop_reason"], kModelUnreachable);
  EXPECT_EQ(end["model_error"], s.model_error);
  auto calls = r.Of("role_call");
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0]["error_kind"], "server");
}

TEST(ModelFaults, AStopDuringACallToASilentModelEndsTheRunWithinASecond) {
  RawServer server([](RawConnection& c) {
    if (c.ReadRequest()) c.Hold();
  });
  std::atomic<bool> stop{false};
  auto model = MakeChatModel("openai:m@" + server.Url() + "/v1", Quick(&stop));
  LlmRun r(*model, 0, &stop);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = true;
  });
  const auto start = std::chrono::steady_clock::now();
  RunSummary s = r.Run();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stopper.join();
  EXPECT_EQ(s.stop_reason, "interrupted");
  EXPECT_LT(took, 1.3);
  ASSERT_GE(r.events.size(), 2u);
  EXPECT_EQ(r.events[r.events.size() - 2]["event"], "interrupted");
  EXPECT_EQ(r.events.back()["event"], "run_end");
  auto calls = r.Of("role_call");
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0]["error_kind"], "interrupted");
}

TEST(ModelFaults, TheClientsHttpRetriesCountInTheModelCallBudget) {
  FakeServer server;
  server.Enqueue({500, R"({"error":{"message":"hiccup","type":"server_error"}})"});
  server.SetDefault({200, testing::OpenAiAnswer(
                              R"({"reasoning":"r","subtasks":["Open the wooden cabinet"]})")});
  auto model = MakeChatModel("openai:m@" + server.Url() + "/v1", Quick());
  Trace trace;
  RunContext run(trace, 3);
  RoleContext context(*model, run);
  LlmPlanner planner(context);
  Knowledge k;
  k.goal = kGoal;
  EXPECT_EQ(planner.Plan(kGoal, k), std::vector<std::string>{"Open the wooden cabinet"});
  EXPECT_EQ(server.Count(), 2u);
  EXPECT_EQ(run.role_calls(), 2);  // one call, one HTTP retry
  EXPECT_EQ(run.stats()["planner"].calls, 2);
  planner.Plan(kGoal, k);  // the third request of the budget
  EXPECT_EQ(run.role_calls(), 3);
  EXPECT_THROW(planner.Plan(kGoal, k), LoopStopped);
  EXPECT_EQ(server.Count(), 3u);
}

TEST(ModelFaults, AHugeAnswerIsCutInTheTrace) {
  const std::string filler(300 * 1024, 'z');
  FakeServer server;
  server.SetDefault({200, testing::OpenAiAnswer(
                              R"({"reasoning":")" + filler + R"(","subtasks":["Open it"]})")});
  auto model = MakeChatModel("openai:m@" + server.Url() + "/v1", Quick());
  Trace trace;
  std::vector<json> events;
  trace.SetObserver([&](const json& e) { events.push_back(e); });
  RunContext run(trace);
  RoleContext context(*model, run);
  LlmPlanner planner(context);
  Knowledge k;
  k.goal = kGoal;
  EXPECT_EQ(planner.Plan(kGoal, k), std::vector<std::string>{"Open it"});
  ASSERT_FALSE(events.empty());
  const std::string raw = events.front()["raw"];
  EXPECT_LT(raw.size(), 70u * 1024);
  EXPECT_NE(raw.find("more bytes not kept in the trace"), std::string::npos);
  EXPECT_LT(events.front()["parsed"].dump().size(), 70u * 1024);
}

}  // namespace
}  // namespace replan
