// What the OpenAI-compatible and Anthropic backends share: the call flow over SendWithRetries,
// the structured-output fallback chain and the reading of answers.
#pragma once

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "replan/llm/chat_model.h"
#include "replan/llm/model_spec.h"
#include "replan/llm/redact.h"
#include "replan/llm/retry.h"

namespace replan {

// Everything a backend needs besides the request.
struct BackendConfig {
  ModelSpec spec;                   // Parsed model spec.
  std::string api_key;              // Secret; empty when the server needs none.
  std::string key_env;              // Variable the key came from, for messages ("" if none).
  double connect_timeout_s = 10.0;  // Connect timeout per attempt.
  double timeout_s = 120.0;         // Total timeout per attempt.
  double deadline_s = 300.0;        // Total time of one call, retries and waits included; 0 = none.
  size_t max_answer_bytes = 4 << 20;  // Larger answers fail with kTooLarge; 0 = no limit.
  RetryPolicy retry;                // Retry counts and delays.
  AttemptObserver observer;         // Sees every attempt (optional).
  const std::atomic<bool>* stop = nullptr;  // Set: calls under way end with kInterrupted.
};

// A ChatModel over HTTP. Subclasses say how to write the body and read the answer for each
// structured-output mode; this class sends, retries, falls back and parses. Every answer and
// every error is cleaned of the key (and of anything shaped like a key) here, before a cache,
// a trace or a terminal sees it.
class HttpChatModel : public ChatModel {
 public:
  // Sends the request, stepping down the structured-output modes when the server rejects one.
  ChatResponse Complete(const ChatRequest& request) override;
  // provider:model.
  std::string Name() const override { return config_.spec.Name(); }

 protected:
  // A backend for `config`; `modes` lists the structured-output modes best first.
  HttpChatModel(BackendConfig config, std::vector<std::string> modes);

  // The URL requests are posted to.
  virtual std::string Endpoint() const = 0;
  // The HTTP headers for `mode` (the key among them).
  virtual std::vector<std::pair<std::string, std::string>> Headers(
      const std::string& mode) const = 0;
  // The JSON body for `request` asking for structured output by `mode` ("none" without schema).
  virtual nlohmann::json BuildBody(const ChatRequest& request, const std::string& mode) const = 0;
  // Reads text, finish reason, refusal, model and token counts from a 2xx body; throws
  // ChatError(kMalformedResponse) when the documented fields are missing.
  virtual void ParseBody(const nlohmann::json& body, const std::string& mode,
                         ChatResponse* response) const = 0;

  // The system prompt for `mode`: with the schema instruction when the server is not told the
  // schema itself.
  static std::string SystemFor(const ChatRequest& request, const std::string& mode);

  // A ChatError(kMalformedResponse) naming the model and quoting the start of the body.
  ChatError Malformed(const std::string& what, const std::string& body) const;

  BackendConfig config_;
  Redactor redactor_;

 private:
  std::vector<std::string> modes_;
  std::atomic<size_t> first_mode_{0};  // Modes before this one were rejected by this server.
};

// "[tag] " for messages, or "".
std::string TagPrefix(const ChatRequest& request);

}  // namespace replan
