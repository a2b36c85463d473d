#include "replan/llm/retry.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

namespace replan {
namespace {

using Clock = std::chrono::steady_clock;

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool Contains(const std::string& haystack, const char* needle) {
  return haystack.find(needle) != std::string::npos;
}

std::string JsonString(const nlohmann::json& j, const char* field) {
  if (!j.is_object() || !j.contains(field)) return "";
  const auto& v = j[field];
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return v.dump();
  return "";
}

bool IsQuotaError(int status, const std::string& code, const std::string& message) {
  if (status == 402) return true;
  std::string c = Lower(code), m = Lower(message);
  for (const char* marker : {"insufficient_quota", "billing", "spend_limit", "quota_exceeded"}) {
    if (Contains(c, marker)) return true;
  }
  for (const char* marker : {"exceeded your current quota", "credit balance", "spend limit",
                             "spending limit", "billing", "insufficient_quota"}) {
    if (Contains(m, marker)) return true;
  }
  return false;
}

// Parses an HTTP date (RFC 7231 IMF-fixdate) into seconds from now.
std::optional<double> SecondsUntilHttpDate(const std::string& value) {
  std::tm tm{};
  char* end = strptime(value.c_str(), "%a, %d %b %Y %H:%M:%S", &tm);
  if (end == nullptr) return std::nullopt;
  time_t when = timegm(&tm);
  return std::difftime(when, std::time(nullptr));
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double Jitter01() {
  thread_local std::mt19937 rng{std::random_device{}()};
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

std::string RequestId(const HttpResponse& response) {
  std::string id = response.Header("x-request-id");
  return id.empty() ? response.Header("request-id") : id;
}

std::string Fix(ChatErrorKind kind, const std::string& key_hint) {
  switch (kind) {
    case ChatErrorKind::kQuota:
      return "the account has no quota or credit left: add credit or raise the spend limit in "
             "the provider's billing settings, or choose another --llm";
    case ChatErrorKind::kAuthentication:
      return key_hint.empty()
                 ? "the server wants a key: put it in an environment variable and name it in the "
                   "spec with ?key_env=VAR"
                 : "the server rejected the key in " + key_hint +
                       ": set it to a valid key for this server";
    case ChatErrorKind::kNotFound:
      return "check the model name and the base URL in the --llm spec";
    case ChatErrorKind::kRateLimited:
      return "the server kept rate-limiting: send fewer requests at once or wait";
    case ChatErrorKind::kServer:
      return "the server kept failing: try again later";
    default:
      return "";
  }
}

// Why an attempt failed, as the retry loop needs it.
struct Failure {
  ChatErrorKind kind = ChatErrorKind::kConnection;
  bool retryable = false;
  std::string what;     // Not yet redacted.
  std::string outcome;  // For the attempt record.
};

Failure JudgeFailure(const HttpResponse& response, const HttpRequest& request,
                     bool cut_by_deadline) {
  Failure f;
  if (response.transport == HttpResponse::Transport::kStopped) {
    f.kind = ChatErrorKind::kInterrupted;
    f.outcome = "interrupted";
    f.what = "stopped (interrupted) while waiting for " + request.url;
  } else if (response.transport == HttpResponse::Transport::kTooLarge) {
    f.kind = ChatErrorKind::kTooLarge;
    f.outcome = "answer_too_large";
    f.what = fmt::format(
        "the answer is larger than the limit of {} bytes ({:.1f} MB); the server sent more than "
        "any chat answer needs (raise the limit with ?max_answer_bytes=N if it is really that "
        "large)",
        request.max_body_bytes, static_cast<double>(request.max_body_bytes) / (1024.0 * 1024.0));
  } else if (response.transport == HttpResponse::Transport::kTimeout) {
    f.kind = cut_by_deadline ? ChatErrorKind::kDeadline : ChatErrorKind::kTimeout;
    f.retryable = !cut_by_deadline;
    f.outcome = "timeout";
    f.what = cut_by_deadline
                 ? fmt::format("no answer before the call's deadline ({:.1f} s)", request.timeout_s)
                 : fmt::format("no answer within {:.1f} s ({})", request.timeout_s,
                               response.transport_error);
  } else if (response.transport == HttpResponse::Transport::kConnection) {
    f.kind = ChatErrorKind::kConnection;
    f.retryable = true;
    f.outcome = "connection";
    f.what = fmt::format("could not reach {}: {}", request.url, response.transport_error);
  } else {
    ErrorVerdict verdict = ClassifyHttpError(response);
    f.kind = verdict.kind;
    f.retryable = verdict.retryable;
    f.outcome = ChatErrorKindName(verdict.kind);
    f.what = fmt::format("HTTP {}{}: {}", response.status,
                         verdict.code.empty() ? "" : " " + verdict.code, verdict.message);
  }
  return f;
}

// The timeout of the next attempt: `timeout_s`, cut to what remains of the deadline (then
// `*cut` is set). Throws ChatError(kDeadline) when nothing remains.
double AttemptTimeout(double timeout_s, const SendContext& context, const std::string& label,
                      int attempt, bool* cut) {
  *cut = false;
  if (!context.deadline) return timeout_s;
  double remaining_s = std::chrono::duration<double>(*context.deadline - Clock::now()).count();
  if (remaining_s <= 0.0) {
    throw ChatError(ChatErrorKind::kDeadline,
                    fmt::format("{}: the call's deadline passed before attempt {}", label, attempt),
                    0, attempt - 1);
  }
  if (remaining_s >= timeout_s) return timeout_s;
  *cut = true;
  return remaining_s;
}

// `response` with every secret taken out of what the server sent: the body, the header values
// and libcurl's error text (which may quote the URL).
void Scrub(const Redactor& redactor, HttpResponse* response) {
  response->body = redactor.Redact(std::move(response->body));
  for (auto& [name, value] : response->headers) value = redactor.Redact(std::move(value));
  response->transport_error = redactor.Redact(std::move(response->transport_error));
}

// Sleeps `seconds`, waking every 50 ms to look at the stop flag; false when it was set.
bool Wait(double seconds, const std::atomic<bool>* stop) {
  const Clock::time_point end =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < end) {
    if (stop != nullptr && stop->load()) return false;
    std::this_thread::sleep_for(std::min<Clock::duration>(std::chrono::milliseconds(50), end - Clock::now()));
  }
  return stop == nullptr || !stop->load();
}

}  // namespace

ErrorVerdict ClassifyHttpError(const HttpResponse& response) {
  ErrorVerdict verdict;
  nlohmann::json body = nlohmann::json::parse(response.body, nullptr, false);
  if (body.is_object() && body.contains("error")) {
    const auto& error = body["error"];
    if (error.is_object()) {
      verdict.message = JsonString(error, "message");
      verdict.code = JsonString(error, "code");
      if (verdict.code.empty()) verdict.code = JsonString(error, "type");
    } else if (error.is_string()) {
      verdict.message = error.get<std::string>();
    }
  }
  if (verdict.message.empty()) verdict.message = response.body.substr(0, 300);
  int status = response.status;
  if (IsQuotaError(status, verdict.code, verdict.message)) {
    verdict.kind = ChatErrorKind::kQuota;
    return verdict;  // Never retried, whatever x-should-retry says.
  }
  if (status == 401 || status == 403) {
    verdict.kind = ChatErrorKind::kAuthentication;
  } else if (status == 404) {
    verdict.kind = ChatErrorKind::kNotFound;
  } else if (status == 408) {
    verdict.kind = ChatErrorKind::kTimeout;
  } else if (status == 429) {
    verdict.kind = ChatErrorKind::kRateLimited;
  } else if (status >= 500 || status == 409) {
    verdict.kind = ChatErrorKind::kServer;
  } else {
    verdict.kind = ChatErrorKind::kBadRequest;
  }
  std::string should_retry = Lower(response.Header("x-should-retry"));
  if (should_retry == "true") {
    verdict.retryable = true;
  } else if (should_retry == "false") {
    verdict.retryable = false;
  } else {
    verdict.retryable = status == 408 || status == 409 || status == 429 || status >= 500;
  }
  return verdict;
}

std::optional<double> ServerRetryDelaySeconds(const HttpResponse& response, double max_s) {
  std::optional<double> delay_s;
  if (std::string ms = response.Header("retry-after-ms"); !ms.empty()) {
    char* end = nullptr;
    double v = std::strtod(ms.c_str(), &end);
    if (end != ms.c_str()) delay_s = v / 1000.0;
  }
  if (!delay_s) {
    if (std::string s = response.Header("retry-after"); !s.empty()) {
      char* end = nullptr;
      double v = std::strtod(s.c_str(), &end);
      delay_s =
          (end != s.c_str() && *end == '\0') ? std::optional<double>(v) : SecondsUntilHttpDate(s);
    }
  }
  if (delay_s && *delay_s >= 0.0 && *delay_s <= max_s) return delay_s;
  return std::nullopt;
}

double RetryDelaySeconds(const HttpResponse& response, int retry_index, const RetryPolicy& policy,
                         double jitter01) {
  if (auto server = ServerRetryDelaySeconds(response, policy.max_retry_after_s)) return *server;
  double backoff =
      std::min(policy.initial_backoff_s * std::pow(2.0, retry_index), policy.max_backoff_s);
  return backoff * (1.0 - 0.25 * jitter01);
}

SendResult SendWithRetries(HttpRequest request, const SendContext& context) {
  static const Redactor kNoSecret;
  const Redactor& redactor = context.redactor != nullptr ? *context.redactor : kNoSecret;
  const double base_timeout_s = request.timeout_s;
  std::string label =
      context.tag.empty() ? context.model : context.model + " [" + context.tag + "]";
  for (int attempt = 1;; ++attempt) {
    bool cut_by_deadline = false;
    request.timeout_s = AttemptTimeout(base_timeout_s, context, label, attempt, &cut_by_deadline);
    if (context.stop != nullptr && context.stop->load()) {
      throw ChatError(ChatErrorKind::kInterrupted,
                      fmt::format("{}: stopped (interrupted) before attempt {}", label, attempt), 0,
                      attempt - 1);
    }
    request.stop = context.stop;
    Clock::time_point start = Clock::now();
    HttpResponse response = HttpPost(request);
    Scrub(redactor, &response);
    AttemptRecord record{context.model,       context.tag, attempt,
                         response.status,     "ok",        RequestId(response),
                         SecondsSince(start), 0.0,         ""};

    if (response.transport == HttpResponse::Transport::kOk && response.status >= 200 &&
        response.status < 300) {
      spdlog::debug("{}: attempt {} HTTP {} in {:.2f} s{}", label, attempt, response.status,
                    record.latency_s,
                    record.request_id.empty() ? "" : ", request-id " + record.request_id);
      if (context.observer) context.observer(record);
      return SendResult{std::move(response), attempt};
    }
    Failure failure = JudgeFailure(response, request, cut_by_deadline);
    ChatErrorKind kind = failure.kind;
    std::string what = redactor.Redact(failure.what);
    record.outcome = failure.outcome;
    record.error = what;
    bool retryable = failure.retryable;

    bool may_retry = retryable && attempt <= context.policy.max_retries;
    double wait_s =
        may_retry ? RetryDelaySeconds(response, attempt - 1, context.policy, Jitter01()) : 0;
    if (may_retry && context.deadline &&
        Clock::now() + std::chrono::duration<double>(wait_s) >= *context.deadline) {
      record.wait_s = 0;
      if (context.observer) context.observer(record);
      throw ChatError(
          ChatErrorKind::kDeadline,
          fmt::format("{}: the call's deadline would pass while waiting {:.2f} s to retry "
                      "after attempt {} ({})",
                      label, wait_s, attempt, what),
          response.status, attempt);
    }
    record.wait_s = may_retry ? wait_s : 0.0;
    if (context.observer) context.observer(record);
    spdlog::log(may_retry ? spdlog::level::info : spdlog::level::debug,
                "{}: attempt {} failed ({}){}", label, attempt, what,
                may_retry ? fmt::format(", retrying in {:.2f} s", wait_s) : std::string());
    if (!may_retry) {
      std::string fix = Fix(kind, context.key_hint);
      throw ChatError(kind,
                      fmt::format("{}: {} (after {} attempt{}){}", label, what, attempt,
                                  attempt == 1 ? "" : "s", fix.empty() ? "" : "; " + fix),
                      response.status, attempt);
    }
    if (!Wait(wait_s, context.stop)) {
      throw ChatError(ChatErrorKind::kInterrupted,
                      fmt::format("{}: stopped (interrupted) while waiting to retry after attempt "
                                  "{} ({})",
                                  label, attempt, what),
                      response.status, attempt);
    }
  }
}

}  // namespace replan
