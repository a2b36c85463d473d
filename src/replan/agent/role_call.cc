#include "replan/agent/role_call.h"

#include <fmt/format.h>

#include <stdexcept>

#include "replan/llm/structured.h"

namespace replan {
namespace {

// Answers longer than this are cut in the trace (the whole answer was still judged): a server
// that sends megabytes must not make the trace that large.
constexpr size_t kMaxRawInTrace = 64 * 1024;

// `text` cut to `max` bytes at a UTF-8 character boundary, saying how much was left out.
std::string CutForTrace(const std::string& text, size_t max) {
  if (text.size() <= max) return text;
  size_t end = max;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end) + fmt::format("... [{} more bytes not kept in the trace]",
                                           text.size() - end);
}

// `value` with every string longer than `max` cut as CutForTrace does.
nlohmann::json CutStringsForTrace(const nlohmann::json& value, size_t max) {
  if (value.is_string()) return CutForTrace(value.get<std::string>(), max);
  if (value.is_array() || value.is_object()) {
    nlohmann::json out = value;
    for (auto& item : out) item = CutStringsForTrace(item, max);
    return out;
  }
  return value;
}

// The stop a failed model call means for the run: a stop asked while it was under way, or a
// model that cannot be reached. Anything else is the role's failure, not the run's.
void StopIfTheRunCannotGoOn(const ChatError& e) {
  if (e.kind() == ChatErrorKind::kInterrupted) throw LoopStopped("interrupted");
  if (IsUnreachable(e.kind())) throw LoopStopped(kModelUnreachable, e.what());
}

}  // namespace

RoleContext::RoleContext(ChatModel& model, RunContext& run) : model_(model), run_(run) {}

ChatRequest RoleContext::BuildRequest(const RoleCall& call) const {
  ChatRequest request;
  request.tag = call.role;
  request.system = FillPrompt(call.prompt->system, call.values, call.prompt->file);
  std::string user = FillPrompt(call.prompt->user, call.values, call.prompt->file);
  request.messages.push_back(call.png.empty() ? ChatMessage::User(user)
                                              : ChatMessage::UserWithImage(user, call.png));
  for (const std::string& png : call.more_pngs) {
    request.messages.back().parts.push_back(ContentPart::Image(png));
  }
  request.json_schema = JsonSchema{call.schema_name, call.schema, true};
  request.max_tokens = call.max_tokens;
  request.temperature = call.temperature;
  return request;
}

std::string RoleContext::Judge(const RoleCall& call, const ChatResponse& response) const {
  if (response.finish_reason == FinishReason::kLength) return "the answer was cut off (too long)";
  if (!response.refusal.empty()) return "the model refused: " + response.refusal;
  std::optional<nlohmann::json> json = response.json;
  if (!json) json = ExtractJson(response.text);
  if (!json) {
    return response.json_error.empty() ? "the answer is not valid JSON" : response.json_error;
  }
  std::string error = ValidateJson(call.schema, *json);
  if (!error.empty()) return "the JSON does not follow the schema: " + error;
  if (call.check) return call.check(*json);
  return "";
}

void RoleContext::Record(const RoleCall& call, int attempt, const ChatResponse* response,
                         const std::string& error, const std::optional<nlohmann::json>& parsed,
                         bool last, const ChatError* chat_error) {
  nlohmann::json event = {{"event", "role_call"},
                          {"role", call.role},
                          {"prompt", call.prompt->file},
                          {"model", ModelFor(call).Name()},
                          {"attempt", attempt},
                          {"inputs", call.inputs.is_null() ? nlohmann::json(call.values)
                                                           : call.inputs}};
  const bool final_failure = !parsed && last;
  RoleStats delta;
  if (response) {
    delta.calls = 1 + response->usage.retries;
    run_.CountExtra(response->usage.retries);
    delta.input_tokens = response->usage.input_tokens;
    delta.output_tokens = response->usage.output_tokens;
    delta.cost_usd = response->usage.cost_usd.value_or(0.0);
    delta.latency_s = response->usage.latency_s;
  }
  if (chat_error) {
    delta.calls = chat_error->attempts();
    run_.CountExtra(chat_error->attempts() - 1);
  }
  if (final_failure) delta.failures = 1;
  run_.Add(call.role, delta);
  if (final_failure) event["failed"] = true;
  if (response) {
    event["raw"] = CutForTrace(response->text, kMaxRawInTrace);
    event["served_model"] = response->model;
    event["tokens"] = {{"input", response->usage.input_tokens},
                       {"output", response->usage.output_tokens}};
    event["latency_s"] = response->usage.latency_s;
    event["cache_hit"] = response->usage.cache_hit;
    if (response->usage.cost_usd) event["cost_usd"] = *response->usage.cost_usd;
  }
  if (parsed) {
    event["parsed"] = CutStringsForTrace(*parsed, kMaxRawInTrace);
    if (parsed->is_object() && parsed->contains("accept")) event["verdict"] = (*parsed)["accept"];
    if (parsed->is_object() && parsed->contains("verdict")) event["verdict"] = (*parsed)["verdict"];
  }
  if (!error.empty()) event["error"] = error;
  if (chat_error) event["error_kind"] = ChatErrorKindName(chat_error->kind());
  run_.trace().Write(std::move(event));
}

std::optional<nlohmann::json> RoleContext::Retry(const RoleCall& call, ChatRequest request,
                                                 const ChatResponse& last, std::string error) {
  ChatResponse previous = last;
  for (int attempt = 1; attempt <= call.retries; ++attempt) {
    request.messages.push_back(ChatMessage::Assistant(previous.text));
    request.messages.push_back(ChatMessage::User(fmt::format(
        "That answer could not be used: {}. Reply again with only a JSON object that follows the "
        "schema.",
        error)));
    run_.Reserve(1);
    ChatResponse response;
    try {
      response = ModelFor(call).Complete(request);
    } catch (const ChatError& e) {
      Record(call, attempt, nullptr, e.what(), std::nullopt, true, &e);
      run_.CheckStop();  // a stop asked meanwhile is the reason, whatever the call met
      StopIfTheRunCannotGoOn(e);
      return std::nullopt;
    }
    error = Judge(call, response);
    if (error.empty()) {
      nlohmann::json json = response.json ? *response.json : *ExtractJson(response.text);
      Record(call, attempt, &response, "", json, true);
      return json;
    }
    Record(call, attempt, &response, error, std::nullopt, attempt == call.retries);
    previous = response;
  }
  return std::nullopt;
}

std::optional<nlohmann::json> RoleContext::Ask(const RoleCall& call) {
  return AskAll({call}).front();
}

std::vector<std::optional<nlohmann::json>> RoleContext::AskAll(const std::vector<RoleCall>& calls) {
  if (calls.empty()) return {};
  for (const auto& c : calls) {
    if (&ModelFor(c) != &ModelFor(calls.front())) {
      throw std::invalid_argument("RoleContext::AskAll: a batch mixes image and text calls");
    }
  }
  std::vector<ChatRequest> requests;
  for (const auto& c : calls) requests.push_back(BuildRequest(c));
  run_.Reserve(static_cast<int>(calls.size()));
  std::vector<ChatOutcome> outcomes;
  ChatModel& model = ModelFor(calls.front());
  if (calls.size() == 1) {
    outcomes.resize(1);
    try {
      outcomes[0].response = model.Complete(requests[0]);
    } catch (const ChatError& e) {
      outcomes[0].error = e;
    }
  } else {
    outcomes = CompleteAll(model, requests, static_cast<int>(calls.size()));
  }
  std::vector<std::optional<nlohmann::json>> answers(calls.size());
  // A stop during the batch ends the run; so does a model that failed every call of it.
  const ChatError* interrupted = nullptr;
  const ChatError* unreachable = nullptr;
  size_t outages = 0;
  for (size_t i = 0; i < calls.size(); ++i) {
    const RoleCall& call = calls[i];
    if (!outcomes[i].response) {
      const ChatError* e = outcomes[i].error ? &*outcomes[i].error : nullptr;
      Record(call, 0, nullptr, e ? e->what() : "no answer", std::nullopt, true, e);
      if (e && e->kind() == ChatErrorKind::kInterrupted) interrupted = e;
      if (e && IsUnreachable(e->kind())) {
        unreachable = e;
        ++outages;
      }
      continue;  // transport errors: no retry here
    }
    const ChatResponse& response = *outcomes[i].response;
    std::string error = Judge(call, response);
    if (error.empty()) {
      answers[i] = response.json ? *response.json : *ExtractJson(response.text);
      Record(call, 0, &response, "", answers[i], true);
      continue;
    }
    Record(call, 0, &response, error, std::nullopt, call.retries == 0);
    if (interrupted == nullptr) answers[i] = Retry(call, requests[i], response, error);
  }
  if (interrupted || unreachable) run_.CheckStop();  // a stop asked meanwhile is the reason
  if (interrupted) StopIfTheRunCannotGoOn(*interrupted);
  if (unreachable && outages == calls.size()) StopIfTheRunCannotGoOn(*unreachable);
  return answers;
}

}  // namespace replan
