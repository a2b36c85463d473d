#include "replan/llm/openai_model.h"

#include "replan/common/jsonl.h"
#include "replan/llm/encoding.h"

namespace replan {
namespace {

nlohmann::json MessageContent(const ChatMessage& message, const std::string& default_detail) {
  // A single text part is sent as a plain string: every compatible server accepts that.
  if (message.parts.size() == 1 && message.parts[0].kind == ContentPart::Kind::kText) {
    return message.parts[0].text;
  }
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& part : message.parts) {
    if (part.kind == ContentPart::Kind::kText) {
      parts.push_back({{"type", "text"}, {"text", part.text}});
    } else {
      nlohmann::json image = {
          {"url", "data:" + part.media_type + ";base64," + Base64Encode(part.image_bytes)}};
      std::string detail = part.detail.empty() ? default_detail : part.detail;
      if (!detail.empty()) image["detail"] = detail;
      parts.push_back({{"type", "image_url"}, {"image_url", image}});
    }
  }
  return parts;
}

int64_t IntField(const nlohmann::json& j, const char* name) {
  return j.is_object() && j.contains(name) && j[name].is_number() ? j[name].get<int64_t>() : 0;
}

}  // namespace

OpenAiChatModel::OpenAiChatModel(BackendConfig config)
    : HttpChatModel(std::move(config), {"json_schema", "json_object", "text"}) {}

std::string OpenAiChatModel::Endpoint() const {
  return config_.spec.base_url + "/chat/completions";
}

std::vector<std::pair<std::string, std::string>> OpenAiChatModel::Headers(
    const std::string&) const {
  std::vector<std::pair<std::string, std::string>> headers = {{"Content-Type", "application/json"}};
  if (!config_.api_key.empty()) headers.emplace_back("Authorization", "Bearer " + config_.api_key);
  return headers;
}

nlohmann::json OpenAiChatModel::BuildBody(const ChatRequest& request,
                                          const std::string& mode) const {
  nlohmann::json messages = nlohmann::json::array();
  std::string system = SystemFor(request, mode);
  if (!system.empty()) messages.push_back({{"role", "system"}, {"content", system}});
  std::string detail = config_.spec.Option("detail");
  for (const auto& message : request.messages) {
    messages.push_back({{"role", message.role == ChatMessage::Role::kUser ? "user" : "assistant"},
                        {"content", MessageContent(message, detail)}});
  }
  nlohmann::json body = {
      {"model", config_.spec.model}, {"messages", messages}, {"temperature", request.temperature},
      {"top_p", request.top_p},      {"seed", request.seed}, {"stream", false}};
  body[config_.spec.Option("tokens_field", "max_tokens")] = request.max_tokens;
  if (request.json_schema && mode == "json_schema") {
    body["response_format"] = {{"type", "json_schema"},
                               {"json_schema",
                                {{"name", request.json_schema->name},
                                 {"strict", request.json_schema->strict},
                                 {"schema", request.json_schema->schema}}}};
  } else if (request.json_schema && mode == "json_object") {
    body["response_format"] = {{"type", "json_object"}};
  }
  return body;
}

void OpenAiChatModel::ParseBody(const nlohmann::json& body, const std::string&,
                                ChatResponse* response) const {
  std::string raw = DumpJson(body);
  if (!body.is_object()) throw Malformed("not a JSON object", raw);
  if (body.contains("error")) throw Malformed("it carries an error", raw);
  if (!body.contains("choices") || !body["choices"].is_array() || body["choices"].empty()) {
    throw Malformed("no choices", raw);
  }
  const auto& choice = body["choices"][0];
  if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object()) {
    throw Malformed("choices[0] has no message", raw);
  }
  const auto& message = choice["message"];
  if (message.contains("content") && message["content"].is_string()) {
    response->text = message["content"].get<std::string>();
  }
  std::string finish = choice.value("finish_reason", nlohmann::json("stop")).is_string()
                           ? choice.value("finish_reason", std::string("stop"))
                           : "stop";
  response->finish_reason = FinishReasonFromName(finish);
  if (message.contains("refusal") && message["refusal"].is_string() &&
      !message["refusal"].get<std::string>().empty()) {
    response->refusal = message["refusal"].get<std::string>();
    response->finish_reason = FinishReason::kRefusal;
  }
  if (body.contains("model") && body["model"].is_string()) response->model = body["model"];
  if (body.contains("usage")) {
    response->usage.input_tokens = IntField(body["usage"], "prompt_tokens");
    response->usage.output_tokens = IntField(body["usage"], "completion_tokens");
  }
}

}  // namespace replan
