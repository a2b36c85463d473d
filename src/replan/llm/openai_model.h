// OpenAI Chat Completions, as served by OpenAI, vLLM, llama.cpp llama-server and Ollama /v1.
#pragma once

#include <memory>

#include "replan/llm/backend.h"

namespace replan {

// POST {base}/chat/completions. Images go as data:image/png;base64 URLs; structured output
// steps down json_schema -> json_object -> text when the server rejects a mode.
class OpenAiChatModel : public HttpChatModel {
 public:
  // A backend for `config` (spec.protocol must be kOpenAi).
  explicit OpenAiChatModel(BackendConfig config);

 protected:
  // {base}/chat/completions.
  std::string Endpoint() const override;
  // Content-Type and, when a key is set, Authorization: Bearer.
  std::vector<std::pair<std::string, std::string>> Headers(const std::string& mode) const override;
  // The chat.completions body for `mode`: none, json_schema, json_object or text.
  nlohmann::json BuildBody(const ChatRequest& request, const std::string& mode) const override;
  // Reads choices[0].message, finish_reason and usage.
  void ParseBody(const nlohmann::json& body, const std::string& mode,
                 ChatResponse* response) const override;
};

}  // namespace replan
