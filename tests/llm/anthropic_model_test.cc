// The Anthropic backend against a scripted server on loopback.
#include <gtest/gtest.h>

#include "replan/llm/encoding.h"
#include "test_util.h"

namespace replan {
namespace {

using namespace replan::testing;

std::string AnthropicError(const std::string& type, const std::string& message) {
  return nlohmann::json{{"type", "error"}, {"error", {{"type", type}, {"message", message}}}}
      .dump();
}

TEST(AnthropicBackend, SendsImageBlocksWithRawBase64AndASystemField) {
  FakeServer server;
  server.Enqueue({200, AnthropicAnswer("The drawer is open.")});
  auto model = MakeChatModel(AnthropicSpec(server), FastOptions());
  ChatRequest request;
  request.system = "You are the RePLan verifier.";
  ChatMessage message;
  message.parts = {ContentPart::Image(TinyPng()),
                   ContentPart::Text("Did the subtask 'open drawer' succeed?")};
  request.messages = {message};
  request.temperature = 0.0;
  request.max_tokens = 1024;
  ChatResponse response = model->Complete(request);

  EXPECT_EQ(response.text, "The drawer is open.");
  EXPECT_EQ(response.finish_reason, FinishReason::kStop);
  EXPECT_EQ(response.usage.input_tokens, 50);
  EXPECT_EQ(response.usage.output_tokens, 7);

  ASSERT_EQ(server.Count(), 1u);
  Received sent = server.Requests()[0];
  EXPECT_EQ(sent.path, "/v1/messages");
  EXPECT_EQ(sent.headers["x-api-key"], kTestKey);
  EXPECT_EQ(sent.headers["anthropic-version"], "2023-06-01");
  EXPECT_EQ(sent.headers.count("authorization"), 0u);
  nlohmann::json body = sent.Json();
  EXPECT_EQ(body["model"], "claude-test");
  EXPECT_EQ(body["max_tokens"], 1024);
  EXPECT_EQ(body["temperature"], 0.0);
  EXPECT_EQ(body["system"], "You are the RePLan verifier.");
  EXPECT_FALSE(body.contains("seed"));
  ASSERT_EQ(body["messages"].size(), 1u);
  const auto& content = body["messages"][0]["content"];
  EXPECT_EQ(
      content[0],
      (nlohmann::json{
          {"type", "image"},
          {"source",
           {{"type", "base64"}, {"media_type", "image/png"}, {"data", Base64Encode(TinyPng())}}}}));
  EXPECT_EQ(content[0]["source"]["data"].get<std::string>().rfind("data:", 0), std::string::npos);
  EXPECT_EQ(content[1],
            (nlohmann::json{{"type", "text"}, {"text", "Did the subtask 'open drawer' succeed?"}}));
}

TEST(AnthropicBackend, AsksForStructuredOutputThenFallsBackToAForcedTool) {
  FakeServer server;
  server.Enqueue({400, AnthropicError("invalid_request_error",
                                      "output_config: Extra inputs are not permitted")});
  nlohmann::json tool_answer = {{"id", "msg_2"},
                                {"type", "message"},
                                {"role", "assistant"},
                                {"model", "claude-test"},
                                {"content",
                                 {{{"type", "tool_use"},
                                   {"id", "toolu_1"},
                                   {"name", "perceiver_answer"},
                                   {"input", {{"answer", "yes"}, {"confidence", 0.7}}}}}},
                                {"stop_reason", "tool_use"},
                                {"usage", {{"input_tokens", 60}, {"output_tokens", 12}}}};
  server.Enqueue({200, tool_answer.dump()});
  auto model = MakeChatModel(AnthropicSpec(server), FastOptions());
  ChatResponse response = model->Complete(SchemaRequest());
  ASSERT_TRUE(response.json.has_value()) << response.json_error;
  EXPECT_EQ((*response.json)["confidence"], 0.7);
  EXPECT_EQ(response.structured_mode, "tool");
  EXPECT_EQ(response.finish_reason, FinishReason::kStop);
  auto sent = server.Requests();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0].Json()["output_config"]["format"]["type"], "json_schema");
  EXPECT_EQ(sent[0].Json()["output_config"]["format"]["schema"]["required"],
            (nlohmann::json{"answer", "confidence"}));
  EXPECT_EQ(sent[1].Json()["tool_choice"],
            (nlohmann::json{{"type", "tool"}, {"name", "perceiver_answer"}}));
  EXPECT_EQ(sent[1].Json()["tools"][0]["input_schema"]["type"], "object");
}

TEST(AnthropicBackend, Retries529OverloadedThenSucceeds) {
  FakeServer server;
  server.Enqueue({529, AnthropicError("overloaded_error", "Overloaded")});
  server.Enqueue({200, AnthropicAnswer("fine")});
  auto model = MakeChatModel(AnthropicSpec(server), FastOptions());
  ChatRequest request;
  request.messages = {ChatMessage::User("hi")};
  ChatResponse response = model->Complete(request);
  EXPECT_EQ(response.text, "fine");
  EXPECT_EQ(response.usage.retries, 1);
}

TEST(AnthropicBackend, MaxTokensAndRefusalStopReasons) {
  FakeServer server;
  server.Enqueue({200, AnthropicAnswer("{\"answer\": \"y", "max_tokens")});
  server.Enqueue({200, AnthropicAnswer("I won't answer that.", "refusal")});
  auto model = MakeChatModel(AnthropicSpec(server, "&structured=output_config"), FastOptions());
  ChatResponse truncated = model->Complete(SchemaRequest());
  EXPECT_EQ(truncated.finish_reason, FinishReason::kLength);
  EXPECT_FALSE(truncated.json.has_value());
  ChatResponse refused = model->Complete(SchemaRequest());
  EXPECT_EQ(refused.finish_reason, FinishReason::kRefusal);
  EXPECT_EQ(refused.refusal, "I won't answer that.");
  EXPECT_FALSE(refused.Ok());
}

TEST(AnthropicBackend, ABillingErrorFailsWithoutRetry) {
  FakeServer server;
  server.SetDefault({400,
                     AnthropicError("invalid_request_error",
                                    "Your credit balance is too low to access the Anthropic API."),
                     {{"x-should-retry", "true"}}});
  auto model = MakeChatModel(AnthropicSpec(server), FastOptions());
  try {
    model->Complete(SchemaRequest());
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kQuota) << e.what();
  }
  EXPECT_EQ(server.Count(), 1u);  // Neither retried nor taken for a schema rejection.
}

}  // namespace
}  // namespace replan
