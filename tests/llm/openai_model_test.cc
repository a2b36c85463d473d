// The OpenAI-compatible backend against a scripted server on loopback.
#include <gtest/gtest.h>

#include <chrono>

#include "replan/llm/encoding.h"
#include "test_util.h"

namespace replan {
namespace {

using namespace replan::testing;
using Clock = std::chrono::steady_clock;

TEST(OpenAiBackend, SendsTextAndImageAsADataUrlAndReadsTheAnswer) {
  FakeServer server;
  server.Enqueue({200, OpenAiAnswer("The lemon is in the bowl.")});
  auto model = MakeChatModel(OpenAiSpec(server, "&detail=low"), FastOptions());
  ChatRequest request;
  request.system = "You are the RePLan perceiver.";
  request.messages = {ChatMessage::UserWithImage("Is the lemon inside the bowl?", TinyPng())};
  request.temperature = 0.0;
  request.seed = 1234;
  request.max_tokens = 512;
  ChatResponse response = model->Complete(request);

  EXPECT_EQ(response.text, "The lemon is in the bowl.");
  EXPECT_EQ(response.finish_reason, FinishReason::kStop);
  EXPECT_EQ(response.usage.input_tokens, 123);
  EXPECT_EQ(response.usage.output_tokens, 20);
  EXPECT_EQ(response.usage.retries, 0);
  EXPECT_FALSE(response.usage.cache_hit);
  EXPECT_TRUE(response.Ok());

  ASSERT_EQ(server.Count(), 1u);
  Received sent = server.Requests()[0];
  EXPECT_EQ(sent.path, "/v1/chat/completions");
  EXPECT_EQ(sent.headers["authorization"], std::string("Bearer ") + kTestKey);
  nlohmann::json body = sent.Json();
  EXPECT_EQ(body["model"], "test-model");
  EXPECT_EQ(body["temperature"], 0.0);
  EXPECT_EQ(body["seed"], 1234);
  EXPECT_EQ(body["max_tokens"], 512);
  EXPECT_EQ(body["top_p"], 1.0);
  EXPECT_FALSE(body.contains("response_format"));
  ASSERT_EQ(body["messages"].size(), 2u);
  EXPECT_EQ(body["messages"][0],
            (nlohmann::json{{"role", "system"}, {"content", "You are the RePLan perceiver."}}));
  const auto& content = body["messages"][1]["content"];
  EXPECT_EQ(body["messages"][1]["role"], "user");
  EXPECT_EQ(content[0],
            (nlohmann::json{{"type", "text"}, {"text", "Is the lemon inside the bowl?"}}));
  EXPECT_EQ(content[1]["type"], "image_url");
  EXPECT_EQ(content[1]["image_url"]["url"], "data:image/png;base64," + Base64Encode(TinyPng()));
  EXPECT_EQ(content[1]["image_url"]["detail"], "low");
}

TEST(OpenAiBackend, SendsTheSchemaAsJsonSchemaAndParsesTheAnswer) {
  FakeServer server;
  server.Enqueue({200, OpenAiAnswer(R"({"answer":"yes","confidence":0.8})")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatResponse response = model->Complete(SchemaRequest());
  ASSERT_TRUE(response.json.has_value()) << response.json_error;
  EXPECT_EQ((*response.json)["answer"], "yes");
  EXPECT_EQ(response.structured_mode, "json_schema");
  nlohmann::json format = server.Requests()[0].Json()["response_format"];
  EXPECT_EQ(format["type"], "json_schema");
  EXPECT_EQ(format["json_schema"]["name"], "perceiver_answer");
  EXPECT_EQ(format["json_schema"]["strict"], true);
  EXPECT_EQ(format["json_schema"]["schema"]["required"], (nlohmann::json{"answer", "confidence"}));
}

TEST(OpenAiBackend, FallsBackToJsonObjectThenTextWhenTheServerRejectsTheSchema) {
  FakeServer server;
  std::string rejected =
      OpenAiError("Either \"json_schema\" or \"grammar\" can be specified, but not both",
                  "invalid_request_error", "");
  server.Enqueue({400, rejected});
  server.Enqueue(
      {400, OpenAiError("response_format json_object unsupported", "invalid_request_error", "")});
  server.Enqueue(
      {200, OpenAiAnswer("Sure:\n```json\n{\"answer\":\"no\",\"confidence\":0.3}\n```")});
  server.Enqueue({200, OpenAiAnswer(R"({"answer":"yes","confidence":0.9})")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());

  ChatResponse first = model->Complete(SchemaRequest());
  ASSERT_TRUE(first.json.has_value()) << first.json_error;
  EXPECT_EQ((*first.json)["answer"], "no");
  EXPECT_EQ(first.structured_mode, "text");
  EXPECT_EQ(first.usage.retries, 2);
  auto sent = server.Requests();
  ASSERT_EQ(sent.size(), 3u);
  EXPECT_EQ(sent[0].Json()["response_format"]["type"], "json_schema");
  EXPECT_EQ(sent[1].Json()["response_format"]["type"], "json_object");
  EXPECT_FALSE(sent[2].Json().contains("response_format"));
  // Without server-side constraints the schema is in the system prompt.
  EXPECT_NE(sent[2].Json()["messages"][0]["content"].get<std::string>().find("\"confidence\""),
            std::string::npos);

  // The model remembers what the server accepts and starts there next time.
  ChatResponse second = model->Complete(SchemaRequest());
  EXPECT_EQ(second.structured_mode, "text");
  EXPECT_EQ(server.Count(), 4u);
}

TEST(OpenAiBackend, HonoursRetryAfterOn429) {
  FakeServer server;
  server.Enqueue({429,
                  OpenAiError("Rate limit reached", "requests", "rate_limit_exceeded"),
                  {{"Retry-After", "1"}}});
  server.Enqueue({200, OpenAiAnswer("ok")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  ChatResponse response = model->Complete(request);
  EXPECT_EQ(response.text, "ok");
  EXPECT_EQ(response.usage.retries, 1);
  auto sent = server.Requests();
  ASSERT_EQ(sent.size(), 2u);
  double gap_s = sent[1].at_s - sent[0].at_s;
  EXPECT_GE(gap_s, 0.95);
  EXPECT_LT(gap_s, 1.6);
}

TEST(OpenAiBackend, PrefersRetryAfterMs) {
  FakeServer server;
  server.Enqueue({429,
                  OpenAiError("Rate limit reached", "requests", "rate_limit_exceeded"),
                  {{"retry-after-ms", "300"}, {"Retry-After", "5"}}});
  server.Enqueue({200, OpenAiAnswer("ok")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  EXPECT_EQ(model->Complete(request).text, "ok");
  auto sent = server.Requests();
  double gap_s = sent[1].at_s - sent[0].at_s;
  EXPECT_GE(gap_s, 0.29);
  EXPECT_LT(gap_s, 1.0);
}

TEST(OpenAiBackend, Retries500ThenSucceeds) {
  FakeServer server;
  server.Enqueue({500, OpenAiError("The server had an error", "server_error", "")});
  server.Enqueue({503, "upstream unavailable"});
  server.Enqueue({200, OpenAiAnswer("recovered")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  ChatResponse response = model->Complete(request);
  EXPECT_EQ(response.text, "recovered");
  EXPECT_EQ(response.usage.retries, 2);
  EXPECT_EQ(server.Count(), 3u);
}

TEST(OpenAiBackend, GivesUpAfterTheRetryBudgetWithTheLastError) {
  FakeServer server;
  server.SetDefault({500, OpenAiError("The server had an error", "server_error", "")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  try {
    model->Complete(request);
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kServer);
    EXPECT_EQ(e.attempts(), 3);
    EXPECT_NE(std::string(e.what()).find("HTTP 500"), std::string::npos) << e.what();
  }
  EXPECT_EQ(server.Count(), 3u);
}

TEST(OpenAiBackend, XShouldRetryFalseStopsRetrying) {
  FakeServer server;
  server.SetDefault({503, OpenAiError("busy", "server_error", ""), {{"x-should-retry", "false"}}});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  EXPECT_THROW(model->Complete(request), ChatError);
  EXPECT_EQ(server.Count(), 1u);
}

TEST(OpenAiBackend, TimesOutWhenTheServerIsSilent) {
  FakeServer server;
  server.SetDefault({200, OpenAiAnswer("late"), {}, 3.0});
  auto model = MakeChatModel(OpenAiSpec(server, "&timeout_s=0.4&retries=0"), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  auto start = Clock::now();
  try {
    model->Complete(request);
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kTimeout) << e.what();
    EXPECT_NE(std::string(e.what()).find("no answer within"), std::string::npos) << e.what();
  }
  EXPECT_LT(Since(start), 1.5);
}

TEST(OpenAiBackend, RetriesATimeoutAndSucceeds) {
  FakeServer server;
  server.Enqueue({200, OpenAiAnswer("late"), {}, 2.0});
  server.Enqueue({200, OpenAiAnswer("on time")});
  auto model = MakeChatModel(OpenAiSpec(server, "&timeout_s=0.3"), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  ChatResponse response = model->Complete(request);
  EXPECT_EQ(response.text, "on time");
  EXPECT_EQ(response.usage.retries, 1);
}

TEST(OpenAiBackend, TheTotalDeadlineCutsRetriesShort) {
  FakeServer server;
  server.SetDefault({429,
                     OpenAiError("Rate limit reached", "requests", "rate_limit_exceeded"),
                     {{"Retry-After", "2"}}});
  auto model = MakeChatModel(OpenAiSpec(server, "&retries=5"), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  request.deadline_s = 1.0;
  auto start = Clock::now();
  try {
    model->Complete(request);
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kDeadline) << e.what();
  }
  EXPECT_LT(Since(start), 0.9);  // It does not sleep into a wait that would pass the deadline.
  EXPECT_EQ(server.Count(), 1u);
}

TEST(OpenAiBackend, AMalformedBodyIsAClearErrorWithoutRetry) {
  FakeServer server;
  server.Enqueue({200, "{\"choices\": [ {\"message\": "});
  server.Enqueue({200, R"({"object":"chat.completion","data":[]})"});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  for (const char* what : {"not JSON", "no choices"}) {
    try {
      model->Complete(request);
      FAIL() << "no error";
    } catch (const ChatError& e) {
      EXPECT_EQ(e.kind(), ChatErrorKind::kMalformedResponse);
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(server.Count(), 2u);
}

TEST(OpenAiBackend, FinishReasonLengthMarksTheJsonAsTruncated) {
  FakeServer server;
  server.Enqueue({200, OpenAiAnswer(R"({"answer":"ye)", "length")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatResponse response = model->Complete(SchemaRequest());
  EXPECT_EQ(response.finish_reason, FinishReason::kLength);
  EXPECT_FALSE(response.json.has_value());
  EXPECT_NE(response.json_error.find("max_tokens"), std::string::npos);
  EXPECT_FALSE(response.Ok());
}

TEST(OpenAiBackend, ARefusalIsReportedNotParsed) {
  FakeServer server;
  server.Enqueue({200, OpenAiAnswer("", "stop", "I can't help with that.")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatResponse response = model->Complete(SchemaRequest());
  EXPECT_EQ(response.finish_reason, FinishReason::kRefusal);
  EXPECT_EQ(response.refusal, "I can't help with that.");
  EXPECT_FALSE(response.json.has_value());
  EXPECT_NE(response.json_error.find("refused"), std::string::npos);
}

TEST(OpenAiBackend, AnAnswerThatBreaksTheSchemaSaysWhere) {
  FakeServer server;
  server.Enqueue({200, OpenAiAnswer(R"({"answer":"yes"})")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatResponse response = model->Complete(SchemaRequest());
  EXPECT_FALSE(response.json.has_value());
  EXPECT_NE(response.json_error.find("confidence"), std::string::npos) << response.json_error;
}

TEST(OpenAiBackend, AQuotaErrorFailsAtOnceAndSaysWhatToFix) {
  FakeServer server;
  server.SetDefault(
      {429,
       OpenAiError("You exceeded your current quota, please check your plan and billing details.",
                   "insufficient_quota", "insufficient_quota"),
       {{"Retry-After", "1"}}});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  auto start = Clock::now();
  try {
    model->Complete(request);
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kQuota);
    EXPECT_EQ(e.http_status(), 429);
    EXPECT_NE(std::string(e.what()).find("add credit"), std::string::npos) << e.what();
  }
  EXPECT_EQ(server.Count(), 1u);
  EXPECT_LT(Since(start), 0.5);
}

TEST(OpenAiBackend, AnAuthenticationErrorNamesTheVariableNotTheKey) {
  FakeServer server;
  server.SetDefault({401, OpenAiError(std::string("Incorrect API key provided: ") + kTestKey + ".",
                                      "invalid_request_error", "invalid_api_key")});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  try {
    model->Complete(request);
    FAIL() << "no error";
  } catch (const ChatError& e) {
    std::string what = e.what();
    EXPECT_EQ(e.kind(), ChatErrorKind::kAuthentication);
    EXPECT_NE(what.find(std::string("$") + kTestKeyEnv), std::string::npos) << what;
    EXPECT_EQ(what.find(kTestKey), std::string::npos) << what;
    EXPECT_EQ(what.find("SECRET"), std::string::npos) << what;
  }
  EXPECT_EQ(server.Count(), 1u);
}

TEST(OpenAiBackend, ALocalServerWithoutKeyGetsNoAuthorizationHeader) {
  FakeServer server;
  server.Enqueue({200, OpenAiAnswer("ok")});
  setenv("OPENAI_API_KEY", "sk-public-should-not-leave-home-123", 1);
  auto model = MakeChatModel("vllm:qwen@" + server.Url() + "/v1", FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  EXPECT_EQ(model->Complete(request).text, "ok");
  EXPECT_EQ(server.Requests()[0].headers.count("authorization"), 0u);
  unsetenv("OPENAI_API_KEY");
}

TEST(OpenAiBackend, SixConcurrentRequestsAreInFlightTogether) {
  FakeServer server;
  server.SetDefault({200, OpenAiAnswer("done"), {}, 0.5});
  auto model = MakeChatModel(OpenAiSpec(server), FastOptions());
  std::vector<ChatRequest> requests(6);
  for (int i = 0; i < 6; ++i)
    requests[i].messages = {ChatMessage::User("question " + std::to_string(i))};
  auto start = Clock::now();
  std::vector<ChatOutcome> outcomes = CompleteAll(*model, requests, 6);
  double elapsed_s = Since(start);
  ASSERT_EQ(outcomes.size(), 6u);
  for (const auto& o : outcomes) {
    ASSERT_TRUE(o.response.has_value()) << (o.error ? o.error->what() : "");
    EXPECT_EQ(o.response->text, "done");
  }
  EXPECT_EQ(server.MaxInFlight(), 6);
  EXPECT_LT(elapsed_s, 1.5);  // Six 0.5 s answers one after another would take 3 s.
}

}  // namespace
}  // namespace replan
