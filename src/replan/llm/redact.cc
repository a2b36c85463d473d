#include "replan/llm/redact.h"

#include <algorithm>
#include <cctype>

namespace replan {
namespace {

bool IsKeyChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '*';
}

}  // namespace

Redactor::Redactor(std::string secret) {
  if (secret.size() >= 4) secrets_.push_back(std::move(secret));
}

Redactor::Redactor(const std::vector<std::string>& secrets) {
  for (const auto& secret : secrets) {
    if (secret.size() >= 4) secrets_.push_back(secret);
  }
  // A secret that holds another is removed first, whole.
  std::sort(secrets_.begin(), secrets_.end(),
            [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
}

std::string Redactor::Redact(std::string text) const {
  static const std::string kMark = "[redacted]";
  for (const auto& secret : secrets_) {
    for (size_t pos = text.find(secret); pos != std::string::npos; pos = text.find(secret, pos)) {
      text.replace(pos, secret.size(), kMark);
      pos += kMark.size();
    }
  }
  // Servers echo partial keys in 401 messages ("Incorrect API key provided: sk-proj-****abcd").
  for (size_t pos = text.find("sk-"); pos != std::string::npos; pos = text.find("sk-", pos)) {
    if (pos > 0 && IsKeyChar(text[pos - 1])) {
      pos += 3;
      continue;
    }
    size_t end = pos + 3;
    while (end < text.size() && IsKeyChar(text[end])) ++end;
    if (end - pos >= 8) {
      text.replace(pos, end - pos, kMark);
      pos += kMark.size();
    } else {
      pos = end;
    }
  }
  return text;
}

nlohmann::json Redactor::RedactJson(const nlohmann::json& value) const {
  if (value.is_string()) return Redact(value.get<std::string>());
  if (value.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : value) out.push_back(RedactJson(item));
    return out;
  }
  if (value.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, item] : value.items()) out[Redact(name)] = RedactJson(item);
    return out;
  }
  return value;
}

void RedactResponse(const Redactor& redactor, ChatResponse* response) {
  response->text = redactor.Redact(std::move(response->text));
  response->refusal = redactor.Redact(std::move(response->refusal));
  response->model = redactor.Redact(std::move(response->model));
  response->request_id = redactor.Redact(std::move(response->request_id));
  response->json_error = redactor.Redact(std::move(response->json_error));
  if (response->json) *response->json = redactor.RedactJson(*response->json);
}

}  // namespace replan
