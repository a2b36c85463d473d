#include "replan/llm/anthropic_model.h"

#include "replan/common/jsonl.h"
#include "replan/llm/encoding.h"

namespace replan {
namespace {

constexpr char kApiVersion[] = "2023-06-01";

nlohmann::json Blocks(const ChatMessage& message) {
  nlohmann::json blocks = nlohmann::json::array();
  for (const auto& part : message.parts) {
    if (part.kind == ContentPart::Kind::kText) {
      blocks.push_back({{"type", "text"}, {"text", part.text}});
    } else {
      blocks.push_back({{"type", "image"},
                        {"source",
                         {{"type", "base64"},
                          {"media_type", part.media_type},
                          {"data", Base64Encode(part.image_bytes)}}}});
    }
  }
  return blocks;
}

FinishReason FromStopReason(const std::string& stop_reason, const std::string& mode) {
  if (stop_reason == "end_turn" || stop_reason == "stop_sequence") return FinishReason::kStop;
  if (stop_reason == "max_tokens") return FinishReason::kLength;
  if (stop_reason == "refusal") return FinishReason::kRefusal;
  if (stop_reason == "tool_use")
    return mode == "tool" ? FinishReason::kStop : FinishReason::kToolCalls;
  return FinishReason::kOther;
}

}  // namespace

AnthropicChatModel::AnthropicChatModel(BackendConfig config)
    : HttpChatModel(std::move(config), {"output_config", "tool", "text"}) {}

std::string AnthropicChatModel::Endpoint() const {
  const std::string& base = config_.spec.base_url;
  bool has_v1 = base.size() >= 3 && base.compare(base.size() - 3, 3, "/v1") == 0;
  return base + (has_v1 ? "/messages" : "/v1/messages");
}

std::vector<std::pair<std::string, std::string>> AnthropicChatModel::Headers(
    const std::string&) const {
  std::vector<std::pair<std::string, std::string>> headers = {{"content-type", "application/json"},
                                                              {"anthropic-version", kApiVersion}};
  if (!config_.api_key.empty()) headers.emplace_back("x-api-key", config_.api_key);
  return headers;
}

nlohmann::json AnthropicChatModel::BuildBody(const ChatRequest& request,
                                             const std::string& mode) const {
  nlohmann::json messages = nlohmann::json::array();
  for (const auto& message : request.messages) {
    messages.push_back({{"role", message.role == ChatMessage::Role::kUser ? "user" : "assistant"},
                        {"content", Blocks(message)}});
  }
  // No seed: the Messages API has none and rejects unknown fields. No top_p: newer models
  // refuse temperature and top_p together.
  nlohmann::json body = {{"model", config_.spec.model},
                         {"max_tokens", request.max_tokens},
                         {"temperature", request.temperature},
                         {"messages", messages}};
  std::string system = SystemFor(request, mode);
  if (!system.empty()) body["system"] = system;
  if (request.json_schema && mode == "output_config") {
    body["output_config"] = {
        {"format", {{"type", "json_schema"}, {"schema", request.json_schema->schema}}}};
  } else if (request.json_schema && mode == "tool") {
    body["tools"] = nlohmann::json::array({{{"name", request.json_schema->name},
                                            {"description", "Report the answer."},
                                            {"input_schema", request.json_schema->schema}}});
    body["tool_choice"] = {{"type", "tool"}, {"name", request.json_schema->name}};
  }
  return body;
}

void AnthropicChatModel::ParseBody(const nlohmann::json& body, const std::string& mode,
                                   ChatResponse* response) const {
  std::string raw = DumpJson(body);
  if (!body.is_object()) throw Malformed("not a JSON object", raw);
  if (body.value("type", std::string()) == "error") throw Malformed("it carries an error", raw);
  if (!body.contains("content") || !body["content"].is_array())
    throw Malformed("no content array", raw);
  std::string tool_input;
  for (const auto& block : body["content"]) {
    if (!block.is_object()) continue;
    std::string type = block.value("type", std::string());
    if (type == "text" && block.contains("text") && block["text"].is_string()) {
      response->text += block["text"].get<std::string>();
    } else if (type == "tool_use" && block.contains("input")) {
      tool_input = DumpJson(block["input"]);
    }
  }
  if (mode == "tool" && !tool_input.empty()) response->text = tool_input;
  std::string stop_reason = body.contains("stop_reason") && body["stop_reason"].is_string()
                                ? body["stop_reason"].get<std::string>()
                                : "";
  response->finish_reason = FromStopReason(stop_reason, mode);
  if (response->finish_reason == FinishReason::kRefusal) response->refusal = response->text;
  if (body.contains("model") && body["model"].is_string()) response->model = body["model"];
  if (body.contains("usage") && body["usage"].is_object()) {
    response->usage.input_tokens = body["usage"].value("input_tokens", int64_t{0});
    response->usage.output_tokens = body["usage"].value("output_tokens", int64_t{0});
  }
}

}  // namespace replan
