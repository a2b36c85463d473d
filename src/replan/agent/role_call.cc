#include "replan/agent/role_call.h"

#include <fmt/format.h>

#include <stdexcept>

#include "replan/llm/structured.h"

namespace replan {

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
                         bool last) {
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
    delta.calls = 1;
    delta.input_tokens = response->usage.input_tokens;
    delta.output_tokens = response->usage.output_tokens;
    delta.cost_usd = response->usage.cost_usd.value_or(0.0);
    delta.latency_s = response->usage.latency_s;
  }
  if (final_failure) delta.failures = 1;
  run_.Add(call.role, delta);
  if (final_failure) event["failed"] = true;
  if (response) {
    event["raw"] = response->text;
    event["served_model"] = response->model;
    event["tokens"] = {{"input", response->usage.input_tokens},
                       {"output", response->usage.output_tokens}};
    event["latency_s"] = response->usage.latency_s;
    event["cache_hit"] = response->usage.cache_hit;
    if (response->usage.cost_usd) event["cost_usd"] = *response->usage.cost_usd;
  }
  if (parsed) {
    event["parsed"] = *parsed;
    if (parsed->is_object() && parsed->contains("accept")) event["verdict"] = (*parsed)["accept"];
    if (parsed->is_object() && parsed->contains("verdict")) event["verdict"] = (*parsed)["verdict"];
  }
  if (!error.empty()) event["error"] = error;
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
      Record(call, attempt, nullptr, e.what(), std::nullopt, true);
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
  for (size_t i = 0; i < calls.size(); ++i) {
    const RoleCall& call = calls[i];
    if (!outcomes[i].response) {
      std::string error = outcomes[i].error ? outcomes[i].error->what() : "no answer";
      Record(call, 0, nullptr, error, std::nullopt, true);  // transport errors: no retry here
      continue;
    }
    const ChatResponse& response = *outcomes[i].response;
    std::string error = Judge(call, response);
    if (error.empty()) {
      answers[i] = response.json ? *response.json : *ExtractJson(response.text);
      Record(call, 0, &response, "", answers[i], true);
      continue;
    }
    Record(call, 0, &response, error, std::nullopt, call.retries == 0);
    answers[i] = Retry(call, requests[i], response, error);
  }
  return answers;
}

}  // namespace replan
