// The retry policy of the official OpenAI/Anthropic SDKs, plus fatal quota errors and deadlines.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "replan/llm/chat_model.h"
#include "replan/llm/http.h"
#include "replan/llm/redact.h"

namespace replan {

// How often and how long to retry.
struct RetryPolicy {
  int max_retries = 2;              // Retries after the first attempt (the SDKs' default).
  double initial_backoff_s = 0.5;   // First backoff when the server names no delay.
  double max_backoff_s = 8.0;       // Backoff cap.
  double max_retry_after_s = 60.0;  // Server delays above this are not trusted (backoff instead).
};

// One HTTP attempt, as logged and handed to an observer (e.g. the run trace).
struct AttemptRecord {
  std::string model;       // Model spec name.
  std::string tag;         // The request's tag.
  int attempt = 1;         // 1-based attempt number.
  int status = 0;          // HTTP status, 0 when there was none.
  std::string outcome;     // "ok", "timeout", "connection", or the error kind.
  std::string request_id;  // Server request id, if any.
  double latency_s = 0.0;  // Duration of this attempt.
  double wait_s = 0.0;     // Wait before the next attempt; 0 when none follows.
  std::string error;       // Redacted error text, empty on success.
};

// Called after every attempt; must be thread-safe.
using AttemptObserver = std::function<void(const AttemptRecord&)>;

// What an error answer means.
struct ErrorVerdict {
  ChatErrorKind kind = ChatErrorKind::kBadRequest;
  bool retryable = false;  // True when another attempt may succeed.
  std::string code;        // Provider error code or type (e.g. "insufficient_quota").
  std::string message;     // Server's message (not yet redacted).
};

// Classifies an HTTP answer with status >= 400 (OpenAI and Anthropic error bodies).
ErrorVerdict ClassifyHttpError(const HttpResponse& response);

// The delay the server asks for (retry-after-ms, then retry-after seconds or HTTP date), when
// present and within [0, max_s].
std::optional<double> ServerRetryDelaySeconds(const HttpResponse& response, double max_s);

// The wait before retry number `retry_index` (0-based): the server's delay, else
// min(initial * 2^n, max) * (1 - 0.25 * jitter01).
double RetryDelaySeconds(const HttpResponse& response, int retry_index, const RetryPolicy& policy,
                         double jitter01);

// What SendWithRetries needs to know about the call.
struct SendContext {
  std::string model;     // For messages and records.
  std::string tag;       // The request's tag.
  std::string key_hint;  // "$OPENAI_API_KEY", or "" if no key.
  RetryPolicy policy;    // Retry counts and delays.
  std::optional<std::chrono::steady_clock::time_point> deadline;  // Total deadline of the call.
  const Redactor* redactor = nullptr;     // Cleans every message and every answer received.
  AttemptObserver observer;               // Optional.
  const std::atomic<bool>* stop = nullptr;  // Set: the attempt or wait under way is abandoned.
};

// The final 2xx answer and the number of attempts it took.
struct SendResult {
  HttpResponse response;
  int attempts = 1;
};

// Sends `request`, retrying by the policy; throws ChatError (kind, status, attempts) when no 2xx
// answer comes. Each attempt's timeout is cut to what remains of the deadline. Every answer is
// cleaned of secrets (body, header values, transport error) before anything reads it. A stop
// ends the call with ChatError(kInterrupted) within a fraction of a second, also during a wait.
SendResult SendWithRetries(HttpRequest request, const SendContext& context);

}  // namespace replan
