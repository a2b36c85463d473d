// Model specs as users write them: PROVIDER:MODEL[@BASE_URL][?OPTION=VALUE&...].
#pragma once

#include <map>
#include <string>

namespace replan {

// The wire protocol a backend speaks.
enum class Protocol { kOpenAi, kAnthropic };

// A parsed model spec. Examples:
//   openai:gpt-4o
//   openai:qwen2.5-vl@http://localhost:8000/v1?key_env=VLLM_KEY
//   anthropic:claude-sonnet-4-5
//   ollama:qwen2.5vl:7b            (openai protocol, http://localhost:11434/v1)
struct ModelSpec {
  std::string provider;                   // As written: openai, anthropic, ollama, vllm, llamacpp.
  Protocol protocol = Protocol::kOpenAi;  // Wire protocol of the provider.
  std::string model;                      // Model name sent to the server.
  std::string base_url;                   // Resolved base URL, e.g. https://api.openai.com/v1.
  std::map<std::string, std::string> options;  // key_env, timeout_s, retries, structured, ...

  // "provider:model": the name used in logs, cache files and price tables.
  std::string Name() const;
  // The option `name`, or `fallback` when the spec does not set it.
  std::string Option(const std::string& name, const std::string& fallback = "") const;
  // True when the base URL is the provider's public API (where a key is mandatory).
  bool IsPublicApi() const;
};

// Parses a spec; throws ChatError(kConfig) naming what is wrong and what is accepted.
ModelSpec ParseModelSpec(const std::string& text);

// The API key for `spec` read from the environment, and in `*key_env` the variable it came
// from ("" when no key is used). The provider's default variable (OPENAI_API_KEY,
// ANTHROPIC_API_KEY) is only sent to the provider's public API; any other server gets a key
// only from a variable named with key_env=VAR. Throws ChatError(kConfig) when a needed key is
// missing.
std::string ResolveApiKey(const ModelSpec& spec, std::string* key_env);

}  // namespace replan
