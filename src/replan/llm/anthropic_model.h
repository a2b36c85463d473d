// The Anthropic Messages API (api.anthropic.com, or any server speaking /v1/messages).
#pragma once

#include "replan/llm/backend.h"

namespace replan {

// POST {base}/v1/messages. Images go as base64 image blocks with a media_type; structured
// output steps down output_config.format -> forced tool -> text when the server rejects a mode.
class AnthropicChatModel : public HttpChatModel {
 public:
  // A backend for `config` (spec.protocol must be kAnthropic).
  explicit AnthropicChatModel(BackendConfig config);

 protected:
  // {base}/v1/messages.
  std::string Endpoint() const override;
  // x-api-key (when set), anthropic-version and content-type.
  std::vector<std::pair<std::string, std::string>> Headers(const std::string& mode) const override;
  // The messages body for `mode`: none, output_config, tool or text.
  nlohmann::json BuildBody(const ChatRequest& request, const std::string& mode) const override;
  // Reads the content blocks, stop_reason and usage.
  void ParseBody(const nlohmann::json& body, const std::string& mode,
                 ChatResponse* response) const override;
};

}  // namespace replan
