// A response cache keyed by a hash of the full request, stored as readable JSON files.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "replan/llm/chat_model.h"

namespace replan {

// off: always ask the server. read-write: answer from the cache, record what is missing.
// replay: answer only from the cache and never touch the network; a miss is an error.
enum class CacheMode { kOff, kReadWrite, kReplay };

// Parses "off", "read-write" (or "rw") and "replay"; throws ChatError(kConfig) otherwise.
CacheMode ParseCacheMode(const std::string& text);
// "off", "read-write" or "replay".
const char* CacheModeName(CacheMode mode);

// Everything that decides the answer, in readable form: model name, system prompt, messages
// (images as media type, size and SHA-256 of their bytes), sampling parameters and schema.
// Never holds a key or headers.
nlohmann::json DescribeRequest(const std::string& model_name, const ChatRequest& request);

// SHA-256 (hex) of the canonical request description: the cache key.
std::string RequestKey(const std::string& model_name, const ChatRequest& request);

// One file per request, `<directory>/<key>.json`, holding the request description and the
// response (text, JSON, finish reason, token counts). Safe to use from many threads.
class ResponseCache {
 public:
  // A cache in `directory` (created on the first store).
  explicit ResponseCache(std::string directory);

  // The stored response for `key`, or nullopt.
  std::optional<ChatResponse> Load(const std::string& key) const;
  // Writes `response` for `key` atomically (temp file + rename).
  void Store(const std::string& key, const nlohmann::json& request_description,
             const ChatResponse& response) const;
  // The file that holds `key`.
  std::string PathFor(const std::string& key) const;
  // The cache directory.
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
};

// Wraps a model with a ResponseCache in the given mode.
class CachingChatModel : public ChatModel {
 public:
  // Caches the answers of `inner` in `directory`.
  CachingChatModel(std::unique_ptr<ChatModel> inner, CacheMode mode, std::string directory);

  // Answers from the cache when it can (usage.cache_hit, cost 0), else asks `inner` and stores
  // the answer; in replay mode a miss throws ChatError(kReplayMiss) naming the request.
  ChatResponse Complete(const ChatRequest& request) override;
  // The inner model's name.
  std::string Name() const override { return inner_->Name(); }

 private:
  std::unique_ptr<ChatModel> inner_;
  CacheMode mode_;
  ResponseCache cache_;
};

}  // namespace replan
