// Shared set-up for the client tests: a model pointed at a FakeServer with a test key.
#pragma once

#include <cstdlib>
#include <memory>
#include <string>

#include "fake_server.h"
#include "replan/llm/factory.h"

namespace replan::testing {

// The key the tests put in the environment; it must never show up in anything written.
inline constexpr char kTestKey[] = "sk-test-0123456789-SECRET-abcdefghij";
inline constexpr char kTestKeyEnv[] = "REPLAN_TEST_LLM_KEY";

// Options with short backoffs so that retry tests stay fast.
inline ChatModelOptions FastOptions() {
  ChatModelOptions options;
  options.retry.initial_backoff_s = 0.05;
  options.retry.max_backoff_s = 0.2;
  options.timeout_s = 5.0;
  return options;
}

// "openai:test-model@http://127.0.0.1:PORT/v1?key_env=REPLAN_TEST_LLM_KEY" (+ extra options).
inline std::string OpenAiSpec(const FakeServer& server, const std::string& extra = "") {
  setenv(kTestKeyEnv, kTestKey, 1);
  return "openai:test-model@" + server.Url() + "/v1?key_env=" + kTestKeyEnv + extra;
}

// The Anthropic spec for the server.
inline std::string AnthropicSpec(const FakeServer& server, const std::string& extra = "") {
  setenv(kTestKeyEnv, kTestKey, 1);
  return "anthropic:claude-test@" + server.Url() + "?key_env=" + kTestKeyEnv + extra;
}

// A request for a perceiver-style yes/no answer with a schema.
inline ChatRequest SchemaRequest() {
  ChatRequest request;
  request.system = "You are the RePLan perceiver.";
  request.messages = {ChatMessage::User("Is the lemon inside the bowl?")};
  request.json_schema =
      JsonSchema{"perceiver_answer",
                 nlohmann::json::parse(R"({"type":"object","properties":{"answer":{"type":"string"},
          "confidence":{"type":"number"}},"required":["answer","confidence"],
          "additionalProperties":false})"),
                 true};
  return request;
}

// Seconds since `start`.
inline double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace replan::testing
