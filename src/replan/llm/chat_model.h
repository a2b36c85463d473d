// The seam between the roles (planner, perceiver, verifier) and the language models they call.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace replan {

// One piece of a message: text, or an image given as its encoded bytes (PNG from the renderer).
struct ContentPart {
  enum class Kind { kText, kImage };
  Kind kind = Kind::kText;
  std::string text;                      // kText: the text.
  std::string image_bytes;               // kImage: the encoded file bytes (not base64).
  std::string media_type = "image/png";  // kImage: image/png, image/jpeg, image/webp or image/gif.
  std::string detail;                    // kImage: OpenAI "low|high|auto"; empty = not sent.

  // A text part.
  static ContentPart Text(std::string text);
  // An image part from encoded bytes (PNG unless `media_type` says otherwise).
  static ContentPart Image(std::string bytes, std::string media_type = "image/png");
};

// One turn of the conversation.
struct ChatMessage {
  enum class Role { kUser, kAssistant };
  Role role = Role::kUser;
  std::vector<ContentPart> parts;

  // A user turn with text only.
  static ChatMessage User(std::string text);
  // A user turn with text followed by one image.
  static ChatMessage UserWithImage(std::string text, std::string png_bytes);
  // An assistant turn with text (a previous answer).
  static ChatMessage Assistant(std::string text);
};

// A JSON schema the answer must follow (structured output).
struct JsonSchema {
  std::string name;       // [a-zA-Z0-9_-]{1,64}, e.g. "perceiver_answer".
  nlohmann::json schema;  // The JSON Schema object.
  bool strict = true;     // OpenAI strict mode (every property required, no extras).
};

// Everything one call sends. Sampling parameters are always sent explicitly, because local
// servers otherwise apply their own defaults (Ollama temperature 1.0, llama.cpp random seed).
struct ChatRequest {
  std::string system;                     // System prompt; empty = none.
  std::vector<ChatMessage> messages;      // The conversation, oldest first.
  double temperature = 0.0;               // Sampling temperature.
  double top_p = 1.0;                     // Nucleus sampling (OpenAI-compatible servers only).
  int64_t seed = 1234;                    // Sampling seed (not sent to Anthropic, which has none).
  int max_tokens = 1024;                  // Answer length limit in tokens.
  std::optional<JsonSchema> json_schema;  // Ask for JSON following this schema.
  double deadline_s = 0.0;                // Wall time for the whole call incl. retries; 0 = none.
  std::string tag;                        // Caller's label for logs and errors (e.g. "perceiver").
};

// Why the model stopped.
enum class FinishReason { kStop, kLength, kContentFilter, kRefusal, kToolCalls, kOther };

// "stop", "length", ... for logs and cache files.
const char* FinishReasonName(FinishReason reason);
// The inverse of FinishReasonName; unknown names give kOther.
FinishReason FinishReasonFromName(const std::string& name);

// What one call cost.
struct Usage {
  int64_t input_tokens = 0;        // Prompt tokens as the server counted them.
  int64_t output_tokens = 0;       // Answer tokens as the server counted them.
  double latency_s = 0.0;          // Wall time of the call, retries and waits included.
  int retries = 0;                 // HTTP attempts beyond the first (fallbacks included).
  bool cache_hit = false;          // Answered from the cache without a request.
  std::optional<double> cost_usd;  // Known when a price table lists the model; 0 on a cache hit.
};

// What one call returned. Problems with the answer itself (truncated, refused, not JSON) are
// reported here, not thrown, so that a role can ask again.
struct ChatResponse {
  std::string text;                    // The answer text (for forced-tool JSON: the JSON text).
  std::optional<nlohmann::json> json;  // The parsed answer when a schema was asked and it parsed.
  std::string json_error;              // Why `json` is empty although a schema was asked.
  FinishReason finish_reason = FinishReason::kStop;
  std::string refusal;          // The model's refusal message, if it refused.
  std::string model;            // Model name the server reported.
  std::string request_id;       // Server request id (x-request-id / request-id).
  std::string structured_mode;  // How JSON was asked: json_schema, json_object, tool, ...
  Usage usage;

  // True when the model finished normally and, if a schema was asked, the JSON parsed.
  bool Ok() const;
};

// What went wrong with a call that produced no answer.
enum class ChatErrorKind {
  kConfig,             // Bad model spec, missing key, unreadable file.
  kAuthentication,     // 401/403: the key is wrong or lacks permission.
  kQuota,              // Out of quota, credit or spend limit: not retried.
  kBadRequest,         // 4xx the server will not accept however often we ask.
  kNotFound,           // 404: model or endpoint name wrong.
  kRateLimited,        // 429 after all retries.
  kServer,             // 5xx/529 after all retries.
  kTimeout,            // The server did not answer within the timeout.
  kConnection,         // Could not connect or the connection broke.
  kDeadline,           // The call's total deadline passed.
  kMalformedResponse,  // The server answered something that is not the documented shape.
  kReplayMiss,         // Replay mode and the request is not in the cache.
  kInterrupted,        // The caller's stop flag was set (Ctrl-C) while the call was under way.
  kTooLarge,           // The answer was larger than the configured limit (max_answer_bytes).
};

// True for the kinds that mean the server could not be reached or kept failing after every
// retry (connection, timeout, deadline, 5xx, 429): an outage, not a problem with one request.
bool IsUnreachable(ChatErrorKind kind);

// "quota", "timeout", ... for messages.
const char* ChatErrorKindName(ChatErrorKind kind);

// Thrown by ChatModel::Complete. The message says what happened and what to fix; it never
// contains a key.
class ChatError : public std::runtime_error {
 public:
  // An error of `kind` with a full message; `http_status` 0 when there was no HTTP answer.
  ChatError(ChatErrorKind kind, const std::string& message, int http_status = 0, int attempts = 0);

  // The category of the failure.
  ChatErrorKind kind() const { return kind_; }
  // The last HTTP status seen, 0 when none.
  int http_status() const { return http_status_; }
  // HTTP attempts made before giving up.
  int attempts() const { return attempts_; }

 private:
  ChatErrorKind kind_;
  int http_status_;
  int attempts_;
};

// A language model that answers chat requests. Implementations are thread-safe: several
// threads may call Complete at once (the perceiver asks several questions in parallel).
class ChatModel {
 public:
  virtual ~ChatModel() = default;

  // Sends `request` and returns the answer; throws ChatError when there is none.
  virtual ChatResponse Complete(const ChatRequest& request) = 0;

  // "openai:gpt-4o", "anthropic:claude-...": the model spec without base URL or options.
  virtual std::string Name() const = 0;
};

// The answer to one of several requests sent together: a response or the error message.
struct ChatOutcome {
  std::optional<ChatResponse> response;  // Set when the call succeeded.
  std::optional<ChatError> error;        // Set when it threw ChatError.
};

// Runs `requests` concurrently, at most `max_in_flight` at a time, and returns the outcomes
// in request order.
std::vector<ChatOutcome> CompleteAll(ChatModel& model, const std::vector<ChatRequest>& requests,
                                     int max_in_flight = 6);

}  // namespace replan
