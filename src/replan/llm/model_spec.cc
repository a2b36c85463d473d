#include "replan/llm/model_spec.h"

#include <fmt/format.h>

#include <cstdlib>
#include <vector>

#include "replan/common/strings.h"
#include "replan/llm/chat_model.h"

namespace replan {
namespace {

struct ProviderInfo {
  const char* name;
  Protocol protocol;
  const char* default_base_url;
};

constexpr ProviderInfo kProviders[] = {
    {"openai", Protocol::kOpenAi, "https://api.openai.com/v1"},
    {"anthropic", Protocol::kAnthropic, "https://api.anthropic.com"},
    {"ollama", Protocol::kOpenAi, "http://localhost:11434/v1"},
    {"vllm", Protocol::kOpenAi, "http://localhost:8000/v1"},
    {"llamacpp", Protocol::kOpenAi, "http://localhost:8080/v1"},
};

const std::vector<std::string> kOptionNames = {
    "key_env",    "timeout_s", "connect_timeout_s", "deadline_s",  "retries",
    "structured", "detail",    "tokens_field",      "max_answer_bytes"};

std::string Host(const std::string& url) {
  size_t scheme = url.find("://");
  size_t begin = scheme == std::string::npos ? 0 : scheme + 3;
  size_t end = url.find_first_of("/:?", begin);
  std::string host = url.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  if (size_t at = host.rfind('@'); at != std::string::npos) host = host.substr(at + 1);
  return host;
}

[[noreturn]] void Fail(const std::string& spec, const std::string& why) {
  throw ChatError(
      ChatErrorKind::kConfig,
      fmt::format("model spec '{}': {}; the form is PROVIDER:MODEL[@BASE_URL][?key_env=VAR"
                  "&timeout_s=S&deadline_s=S&retries=N&max_answer_bytes=N&structured=MODE]",
                  spec, why));
}

}  // namespace

std::string ModelSpec::Name() const { return provider + ":" + model; }

std::string ModelSpec::Option(const std::string& name, const std::string& fallback) const {
  auto it = options.find(name);
  return it == options.end() ? fallback : it->second;
}

bool ModelSpec::IsPublicApi() const {
  std::string host = Host(base_url);
  return host == "api.openai.com" || host == "api.anthropic.com";
}

ModelSpec ParseModelSpec(const std::string& text) {
  ModelSpec spec;
  size_t colon = text.find(':');
  if (colon == std::string::npos) Fail(text, "no provider (expected e.g. openai:gpt-4o)");
  spec.provider = text.substr(0, colon);
  if (spec.provider == "llama.cpp") spec.provider = "llamacpp";
  const ProviderInfo* info = nullptr;
  for (const auto& p : kProviders) {
    if (spec.provider == p.name) info = &p;
  }
  if (info == nullptr)
    Fail(text, "unknown provider '" + spec.provider +
                   "' (known: openai, anthropic, ollama, vllm, llamacpp)");
  spec.protocol = info->protocol;

  std::string rest = text.substr(colon + 1);
  if (size_t q = rest.rfind('?'); q != std::string::npos) {
    std::string query = rest.substr(q + 1);
    rest = rest.substr(0, q);
    size_t begin = 0;
    while (begin <= query.size()) {
      size_t end = query.find('&', begin);
      std::string pair =
          query.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
      if (!pair.empty()) {
        size_t eq = pair.find('=');
        if (eq == std::string::npos || eq == 0)
          Fail(text, "option '" + pair + "' is not NAME=VALUE");
        std::string name = pair.substr(0, eq);
        bool known = false;
        for (const auto& n : kOptionNames) known = known || n == name;
        if (!known) {
          Fail(text, fmt::format("unknown option '{}' (did you mean {}?)", name,
                                 JoinNames(ClosestNames(name, kOptionNames, 2), " or ")));
        }
        spec.options[name] = pair.substr(eq + 1);
      }
      if (end == std::string::npos) break;
      begin = end + 1;
    }
  }
  size_t at = rest.find('@');
  spec.model = rest.substr(0, at);
  spec.base_url = at == std::string::npos ? info->default_base_url : rest.substr(at + 1);
  if (spec.model.empty()) Fail(text, "no model name after '" + spec.provider + ":'");
  if (spec.base_url.rfind("http://", 0) != 0 && spec.base_url.rfind("https://", 0) != 0) {
    Fail(text, "the base URL '" + spec.base_url + "' must start with http:// or https://");
  }
  while (!spec.base_url.empty() && spec.base_url.back() == '/') spec.base_url.pop_back();
  // A bare host means the standard /v1 prefix (OpenAI SDK convention: the base includes /v1).
  size_t path = spec.base_url.find('/', spec.base_url.find("://") + 3);
  if (path == std::string::npos && spec.protocol == Protocol::kOpenAi) spec.base_url += "/v1";
  return spec;
}

std::string ResolveApiKey(const ModelSpec& spec, std::string* key_env) {
  std::string named = spec.Option("key_env");
  if (!named.empty()) {
    const char* value = std::getenv(named.c_str());
    if (value == nullptr || *value == '\0') {
      throw ChatError(ChatErrorKind::kConfig,
                      fmt::format("{}: the spec names key_env={} but that environment variable is "
                                  "not set; export it with the key for {}",
                                  spec.Name(), named, spec.base_url));
    }
    *key_env = named;
    return value;
  }
  const char* default_env =
      spec.protocol == Protocol::kAnthropic ? "ANTHROPIC_API_KEY" : "OPENAI_API_KEY";
  if (!spec.IsPublicApi()) {
    key_env->clear();
    return "";  // Local servers usually need no key; never send the public key elsewhere.
  }
  const char* value = std::getenv(default_env);
  if (value == nullptr || *value == '\0') {
    throw ChatError(ChatErrorKind::kConfig,
                    fmt::format("{}: no API key: set the environment variable {} (or name another "
                                "variable with ?key_env=VAR)",
                                spec.Name(), default_env));
  }
  *key_env = default_env;
  return value;
}

}  // namespace replan
