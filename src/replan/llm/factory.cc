#include "replan/llm/factory.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "replan/llm/anthropic_model.h"
#include "replan/llm/file_relay.h"
#include "replan/llm/model_spec.h"
#include "replan/llm/openai_model.h"
#include "replan/llm/redact.h"

namespace replan {
namespace {

double NumberOption(const ModelSpec& spec, const std::string& name, double fallback) {
  std::string text = spec.Option(name);
  if (text.empty()) return fallback;
  char* end = nullptr;
  double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || value < 0) {
    throw ChatError(
        ChatErrorKind::kConfig,
        fmt::format("{}: option {}={} is not a non-negative number", spec.Name(), name, text));
  }
  return value;
}

}  // namespace

namespace {

// The outermost layer of every model: whatever the layers below return or throw (an HTTP
// answer, a cache hit recorded before keys were cleaned, a relayed answer) is cleaned of the
// known secrets and of key-shaped tokens before the caller sees it.
class RedactingChatModel : public ChatModel {
 public:
  RedactingChatModel(std::unique_ptr<ChatModel> inner, Redactor redactor)
      : inner_(std::move(inner)), redactor_(std::move(redactor)) {}

  ChatResponse Complete(const ChatRequest& request) override {
    try {
      ChatResponse response = inner_->Complete(request);
      RedactResponse(redactor_, &response);
      return response;
    } catch (const ChatError& e) {
      throw ChatError(e.kind(), redactor_.Redact(e.what()), e.http_status(), e.attempts());
    }
  }
  std::string Name() const override { return inner_->Name(); }

 private:
  std::unique_ptr<ChatModel> inner_;
  Redactor redactor_;
};

// The values of the variables a key may come from: the providers' defaults and the spec's
// key_env (read only to clean answers, whether or not the key is sent).
std::vector<std::string> KnownSecrets(const std::string& spec_text) {
  std::vector<std::string> names = {"OPENAI_API_KEY", "ANTHROPIC_API_KEY"};
  if (size_t at = spec_text.find("key_env="); at != std::string::npos) {
    names.push_back(spec_text.substr(at + 8, spec_text.find('&', at) - at - 8));
  }
  std::vector<std::string> secrets;
  for (const auto& name : names) {
    if (const char* value = std::getenv(name.c_str()); value != nullptr) secrets.push_back(value);
  }
  return secrets;
}

// "files:DIR[?timeout_s=N]": the file relay, waiting `timeout_s` (default an hour) per answer.
std::unique_ptr<ChatModel> MakeFileRelay(const std::string& spec_text, const ChatModelOptions& options) {
  std::string dir = spec_text.substr(std::string("files:").size());
  double timeout_s = 3600;
  if (const size_t q = dir.find('?'); q != std::string::npos) {
    const std::string option = dir.substr(q + 1);
    dir = dir.substr(0, q);
    const std::string key = "timeout_s=";
    char* end = nullptr;
    const double value = option.rfind(key, 0) == 0 ? std::strtod(option.c_str() + key.size(), &end) : -1;
    if (option.rfind(key, 0) != 0 || end == option.c_str() + key.size() || *end != '\0' || !(value > 0)) {
      throw ChatError(ChatErrorKind::kConfig,
                      fmt::format("files: the only option is timeout_s=SECONDS (a positive number), got '{}'", option));
    }
    timeout_s = value;
  }
  if (dir.empty()) throw ChatError(ChatErrorKind::kConfig, "files: give the relay folder, e.g. files:relay/");
  return std::make_unique<FileRelayChatModel>(dir, timeout_s, options.stop);
}

}  // namespace

std::unique_ptr<ChatModel> MakeChatModel(const std::string& spec_text,
                                         const ChatModelOptions& options) {
  std::unique_ptr<ChatModel> model;
  if (spec_text.rfind("files:", 0) == 0) {
    model = MakeFileRelay(spec_text, options);
  } else if (spec_text == "human") {
    const auto images = std::filesystem::temp_directory_path() / fmt::format("replan-human-{}", getpid());
    model = std::make_unique<TerminalChatModel>(images, std::cin, std::cerr);
  } else {
    BackendConfig config;
    config.spec = ParseModelSpec(spec_text);
    if (options.cache_mode != CacheMode::kReplay) {
      config.api_key = ResolveApiKey(config.spec, &config.key_env);
    }
    config.connect_timeout_s =
        NumberOption(config.spec, "connect_timeout_s", options.connect_timeout_s);
    config.timeout_s = NumberOption(config.spec, "timeout_s", options.timeout_s);
    config.deadline_s = NumberOption(config.spec, "deadline_s", options.deadline_s);
    config.max_answer_bytes = static_cast<size_t>(NumberOption(
        config.spec, "max_answer_bytes", static_cast<double>(options.max_answer_bytes)));
    config.stop = options.stop;
    config.retry = options.retry;
    config.retry.max_retries =
        static_cast<int>(NumberOption(config.spec, "retries", options.retry.max_retries));
    config.observer = options.observer;
    if (config.spec.protocol == Protocol::kAnthropic) {
      model = std::make_unique<AnthropicChatModel>(std::move(config));
    } else {
      model = std::make_unique<OpenAiChatModel>(std::move(config));
    }
  }
  const Redactor redactor(KnownSecrets(spec_text));
  if (options.cache_mode != CacheMode::kOff) {
    // Cleaned below the cache, so that no cache file holds a secret, and above it for answers
    // read from files written elsewhere or before.
    model = std::make_unique<RedactingChatModel>(std::move(model), redactor);
    model =
        std::make_unique<CachingChatModel>(std::move(model), options.cache_mode, options.cache_dir);
  }
  if (options.prices || options.ledger) {
    model = std::make_unique<MeteredChatModel>(std::move(model), options.prices, options.ledger);
  }
  return std::make_unique<RedactingChatModel>(std::move(model), redactor);
}

}  // namespace replan
