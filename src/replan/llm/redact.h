// Keeps secrets out of every string the client logs, throws or writes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "replan/llm/chat_model.h"

namespace replan {

// Replaces known secrets, and anything shaped like a provider key, with "[redacted]".
class Redactor {
 public:
  Redactor() = default;
  // A redactor that also removes the exact `secret` (ignored when shorter than 4 characters).
  explicit Redactor(std::string secret);
  // A redactor that removes every one of `secrets` (those shorter than 4 characters ignored).
  explicit Redactor(const std::vector<std::string>& secrets);

  // `text` with secrets and key-shaped tokens (sk-..., sk-ant-...) replaced.
  std::string Redact(std::string text) const;
  // `value` with Redact applied to every string in it, object member names included.
  nlohmann::json RedactJson(const nlohmann::json& value) const;

 private:
  std::vector<std::string> secrets_;
};

// Applies `redactor` to every string of `response` that came from a server: text, JSON,
// refusal, model name, request id and the JSON error.
void RedactResponse(const Redactor& redactor, ChatResponse* response);

}  // namespace replan
