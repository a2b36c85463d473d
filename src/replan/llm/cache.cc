#include "replan/llm/cache.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "replan/common/jsonl.h"
#include "replan/llm/encoding.h"

namespace replan {
namespace {

namespace fs = std::filesystem;
constexpr int kCacheFormat = 1;

std::string Excerpt(const ChatRequest& request) {
  for (auto it = request.messages.rbegin(); it != request.messages.rend(); ++it) {
    for (const auto& part : it->parts) {
      if (part.kind == ContentPart::Kind::kText) {
        std::string text = part.text.substr(0, 80);
        for (char& c : text) c = c == '\n' ? ' ' : c;
        return text + (part.text.size() > 80 ? "..." : "");
      }
    }
  }
  return "";
}

nlohmann::json ResponseToJson(const ChatResponse& r) {
  nlohmann::json j = {{"text", r.text},
                      {"finish_reason", FinishReasonName(r.finish_reason)},
                      {"model", r.model},
                      {"request_id", r.request_id},
                      {"structured_mode", r.structured_mode},
                      {"usage",
                       {{"input_tokens", r.usage.input_tokens},
                        {"output_tokens", r.usage.output_tokens},
                        {"latency_s", r.usage.latency_s},
                        {"retries", r.usage.retries}}}};
  if (r.json) j["json"] = *r.json;
  if (!r.json_error.empty()) j["json_error"] = r.json_error;
  if (!r.refusal.empty()) j["refusal"] = r.refusal;
  return j;
}

ChatResponse ResponseFromJson(const nlohmann::json& j) {
  ChatResponse r;
  r.text = j.value("text", std::string());
  r.finish_reason = FinishReasonFromName(j.value("finish_reason", std::string("stop")));
  r.model = j.value("model", std::string());
  r.request_id = j.value("request_id", std::string());
  r.structured_mode = j.value("structured_mode", std::string());
  if (j.contains("json")) r.json = j["json"];
  r.json_error = j.value("json_error", std::string());
  r.refusal = j.value("refusal", std::string());
  if (j.contains("usage")) {
    r.usage.input_tokens = j["usage"].value("input_tokens", int64_t{0});
    r.usage.output_tokens = j["usage"].value("output_tokens", int64_t{0});
  }
  return r;
}

}  // namespace

CacheMode ParseCacheMode(const std::string& text) {
  if (text == "off") return CacheMode::kOff;
  if (text == "read-write" || text == "rw") return CacheMode::kReadWrite;
  if (text == "replay") return CacheMode::kReplay;
  throw ChatError(ChatErrorKind::kConfig,
                  "cache mode '" + text + "' is not one of off, read-write, replay");
}

const char* CacheModeName(CacheMode mode) {
  switch (mode) {
    case CacheMode::kOff:
      return "off";
    case CacheMode::kReadWrite:
      return "read-write";
    case CacheMode::kReplay:
      return "replay";
  }
  return "off";
}

nlohmann::json DescribeRequest(const std::string& model_name, const ChatRequest& request) {
  nlohmann::json messages = nlohmann::json::array();
  for (const auto& message : request.messages) {
    nlohmann::json content = nlohmann::json::array();
    for (const auto& part : message.parts) {
      if (part.kind == ContentPart::Kind::kText) {
        content.push_back({{"type", "text"}, {"text", part.text}});
      } else {
        content.push_back({{"type", "image"},
                           {"media_type", part.media_type},
                           {"bytes", part.image_bytes.size()},
                           {"sha256", Sha256Hex(part.image_bytes)},
                           {"detail", part.detail}});
      }
    }
    messages.push_back({{"role", message.role == ChatMessage::Role::kUser ? "user" : "assistant"},
                        {"content", content}});
  }
  nlohmann::json j = {{"model", model_name},
                      {"system", request.system},
                      {"messages", messages},
                      {"temperature", request.temperature},
                      {"top_p", request.top_p},
                      {"seed", request.seed},
                      {"max_tokens", request.max_tokens}};
  if (request.json_schema) {
    j["json_schema"] = {{"name", request.json_schema->name},
                        {"strict", request.json_schema->strict},
                        {"schema", request.json_schema->schema}};
  }
  return j;
}

std::string RequestKey(const std::string& model_name, const ChatRequest& request) {
  // nlohmann::json objects are ordered maps, so their text is canonical.
  return Sha256Hex(fmt::format("replan-llm-cache-v{}\n{}", kCacheFormat,
                               DumpJson(DescribeRequest(model_name, request))));
}

ResponseCache::ResponseCache(std::string directory) : directory_(std::move(directory)) {}

std::string ResponseCache::PathFor(const std::string& key) const {
  return (fs::path(directory_) / (key + ".json")).string();
}

std::optional<ChatResponse> ResponseCache::Load(const std::string& key) const {
  std::ifstream in(PathFor(key));
  if (!in) return std::nullopt;
  std::stringstream buffer;
  buffer << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(buffer.str(), nullptr, false);
  if (j.is_discarded() || !j.contains("response")) {
    throw ChatError(
        ChatErrorKind::kConfig,
        "cache file " + PathFor(key) + " is not valid JSON with a \"response\"; delete it");
  }
  return ResponseFromJson(j["response"]);
}

void ResponseCache::Store(const std::string& key, const nlohmann::json& request_description,
                          const ChatResponse& response) const {
  std::error_code ec;
  fs::create_directories(directory_, ec);
  nlohmann::json j = {{"format", kCacheFormat},
                      {"key", key},
                      {"request", request_description},
                      {"response", ResponseToJson(response)}};
  std::string final_path = PathFor(key);
  std::string temp_path =
      fmt::format("{}.tmp{}", final_path, std::hash<std::thread::id>{}(std::this_thread::get_id()));
  {
    std::ofstream out(temp_path);
    if (!out) {
      throw ChatError(ChatErrorKind::kConfig, "cannot write the cache file " + temp_path);
    }
    out << DumpJson(j, 2) << "\n";
  }
  fs::rename(temp_path, final_path, ec);
  if (ec) throw ChatError(ChatErrorKind::kConfig, "cannot write the cache file " + final_path);
}

CachingChatModel::CachingChatModel(std::unique_ptr<ChatModel> inner, CacheMode mode,
                                   std::string directory)
    : inner_(std::move(inner)), mode_(mode), cache_(std::move(directory)) {}

ChatResponse CachingChatModel::Complete(const ChatRequest& request) {
  if (mode_ == CacheMode::kOff) return inner_->Complete(request);
  auto start = std::chrono::steady_clock::now();
  std::string key = RequestKey(inner_->Name(), request);
  if (auto cached = cache_.Load(key)) {
    cached->usage.cache_hit = true;
    cached->usage.retries = 0;
    cached->usage.cost_usd = 0.0;
    cached->usage.latency_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return *cached;
  }
  if (mode_ == CacheMode::kReplay) {
    throw ChatError(
        ChatErrorKind::kReplayMiss,
        fmt::format("replay: no cached answer for request {}{} to {} (last text: \"{}\"); "
                    "expected the file {}; record it with --cache read-write",
                    request.tag.empty() ? "" : "[" + request.tag + "] ", key.substr(0, 16),
                    inner_->Name(), Excerpt(request), cache_.PathFor(key)));
  }
  ChatResponse response = inner_->Complete(request);
  cache_.Store(key, DescribeRequest(inner_->Name(), request), response);
  return response;
}

}  // namespace replan
