#include "replan/llm/backend.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "replan/common/jsonl.h"
#include "replan/llm/structured.h"

namespace replan {
namespace {

using Clock = std::chrono::steady_clock;

// A server that does not understand a response_format answers 400 (llama.cpp, older vLLM)
// or 422 (some gateways).
bool RejectsMode(const ChatError& e) {
  return e.kind() == ChatErrorKind::kBadRequest &&
         (e.http_status() == 400 || e.http_status() == 422);
}

// Fills response->json, or json_error saying why the answer cannot be used as JSON.
void CheckStructured(const nlohmann::json& schema, ChatResponse* response) {
  switch (response->finish_reason) {
    case FinishReason::kLength:
      response->json_error =
          "the answer was cut off at max_tokens (finish_reason length), so its JSON is incomplete";
      return;
    case FinishReason::kRefusal:
      response->json_error = "the model refused: " +
                             (response->refusal.empty() ? "(no reason given)" : response->refusal);
      return;
    case FinishReason::kContentFilter:
      response->json_error = "the answer was stopped by the content filter";
      return;
    default:
      response->json_error = ParseStructuredAnswer(response->text, schema, &response->json);
  }
}

}  // namespace

std::string TagPrefix(const ChatRequest& request) {
  return request.tag.empty() ? "" : "[" + request.tag + "] ";
}

HttpChatModel::HttpChatModel(BackendConfig config, std::vector<std::string> modes)
    : config_(std::move(config)), redactor_(config_.api_key), modes_(std::move(modes)) {
  std::string forced = config_.spec.Option("structured", "auto");
  if (forced != "auto") {
    bool known = false;
    for (size_t i = 0; i < modes_.size(); ++i) {
      if (modes_[i] == forced) {
        first_mode_ = i;
        known = true;
      }
    }
    if (!known) {
      std::string list;
      for (const auto& m : modes_) list += (list.empty() ? "" : ", ") + m;
      throw ChatError(ChatErrorKind::kConfig,
                      fmt::format("{}: structured={} is not a mode of this backend (auto, {})",
                                  Name(), forced, list));
    }
  }
}

std::string HttpChatModel::SystemFor(const ChatRequest& request, const std::string& mode) {
  if (!request.json_schema || mode == "json_schema" || mode == "output_config" || mode == "tool") {
    return request.system;
  }
  std::string instruction = SchemaInstruction(request.json_schema->schema);
  return request.system.empty() ? instruction : request.system + "\n\n" + instruction;
}

ChatError HttpChatModel::Malformed(const std::string& what, const std::string& body) const {
  std::string quote = body.substr(0, 200);
  return ChatError(ChatErrorKind::kMalformedResponse,
                   redactor_.Redact(fmt::format("{}: the server's answer is not a valid chat "
                                                "response ({}); it begins: {}",
                                                Name(), what, quote)),
                   200, 1);
}

ChatResponse HttpChatModel::Complete(const ChatRequest& request) {
  Clock::time_point start = Clock::now();
  SendContext context;
  context.model = Name();
  context.tag = request.tag;
  context.key_hint = config_.key_env.empty() ? "" : "$" + config_.key_env;
  context.policy = config_.retry;
  context.redactor = &redactor_;
  context.observer = config_.observer;
  context.stop = config_.stop;
  // The request's own deadline, or the model's default one, whichever is shorter.
  double deadline_s = config_.deadline_s;
  if (request.deadline_s > 0 && (deadline_s <= 0 || request.deadline_s < deadline_s)) {
    deadline_s = request.deadline_s;
  }
  if (deadline_s > 0) {
    context.deadline = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(deadline_s));
  }

  std::vector<std::string> modes = request.json_schema ? modes_ : std::vector<std::string>{"none"};
  size_t index = request.json_schema ? first_mode_.load() : 0;
  int attempts = 0;
  for (;; ++index) {
    const std::string& mode = modes[index];
    HttpRequest http;
    http.url = Endpoint();
    http.headers = Headers(mode);
    http.body = DumpJson(BuildBody(request, mode));
    http.connect_timeout_s = config_.connect_timeout_s;
    http.timeout_s = config_.timeout_s;
    http.max_body_bytes = config_.max_answer_bytes;
    SendResult sent;
    try {
      sent = SendWithRetries(std::move(http), context);
    } catch (const ChatError& e) {
      attempts += e.attempts();
      if (!request.json_schema || !RejectsMode(e) || index + 1 >= modes.size()) {
        throw ChatError(e.kind(), e.what(), e.http_status(), attempts);
      }
      spdlog::warn("{}: {}the server rejected structured output '{}'; using '{}' from now on ({})",
                   Name(), TagPrefix(request), mode, modes[index + 1], e.what());
      size_t expected = index;
      first_mode_.compare_exchange_strong(expected, index + 1);
      continue;
    }
    attempts += sent.attempts;

    nlohmann::json body = nlohmann::json::parse(sent.response.body, nullptr, false);
    if (body.is_discarded()) throw Malformed("the body is not JSON", sent.response.body);
    ChatResponse response;
    response.request_id = sent.response.Header("x-request-id");
    if (response.request_id.empty()) response.request_id = sent.response.Header("request-id");
    response.structured_mode = request.json_schema ? mode : "";
    ParseBody(body, mode, &response);
    // The raw body was cleaned before it was parsed; this catches a key the server wrote with
    // JSON escapes, in the answer and in the JSON read from it.
    RedactResponse(redactor_, &response);
    if (request.json_schema) CheckStructured(request.json_schema->schema, &response);
    RedactResponse(redactor_, &response);
    response.usage.retries = attempts - 1;
    response.usage.latency_s = std::chrono::duration<double>(Clock::now() - start).count();
    return response;
  }
}

}  // namespace replan
