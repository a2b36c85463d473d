#include "replan/llm/chat_model.h"

#include <algorithm>
#include <atomic>
#include <thread>

namespace replan {

ContentPart ContentPart::Text(std::string text) {
  ContentPart part;
  part.kind = Kind::kText;
  part.text = std::move(text);
  return part;
}

ContentPart ContentPart::Image(std::string bytes, std::string media_type) {
  ContentPart part;
  part.kind = Kind::kImage;
  part.image_bytes = std::move(bytes);
  part.media_type = std::move(media_type);
  return part;
}

ChatMessage ChatMessage::User(std::string text) {
  return ChatMessage{Role::kUser, {ContentPart::Text(std::move(text))}};
}

ChatMessage ChatMessage::UserWithImage(std::string text, std::string png_bytes) {
  return ChatMessage{
      Role::kUser, {ContentPart::Text(std::move(text)), ContentPart::Image(std::move(png_bytes))}};
}

ChatMessage ChatMessage::Assistant(std::string text) {
  return ChatMessage{Role::kAssistant, {ContentPart::Text(std::move(text))}};
}

const char* FinishReasonName(FinishReason reason) {
  switch (reason) {
    case FinishReason::kStop:
      return "stop";
    case FinishReason::kLength:
      return "length";
    case FinishReason::kContentFilter:
      return "content_filter";
    case FinishReason::kRefusal:
      return "refusal";
    case FinishReason::kToolCalls:
      return "tool_calls";
    case FinishReason::kOther:
      return "other";
  }
  return "other";
}

FinishReason FinishReasonFromName(const std::string& name) {
  for (FinishReason r : {FinishReason::kStop, FinishReason::kLength, FinishReason::kContentFilter,
                         FinishReason::kRefusal, FinishReason::kToolCalls}) {
    if (name == FinishReasonName(r)) return r;
  }
  return FinishReason::kOther;
}

bool ChatResponse::Ok() const { return finish_reason == FinishReason::kStop && json_error.empty(); }

const char* ChatErrorKindName(ChatErrorKind kind) {
  switch (kind) {
    case ChatErrorKind::kConfig:
      return "config";
    case ChatErrorKind::kAuthentication:
      return "authentication";
    case ChatErrorKind::kQuota:
      return "quota";
    case ChatErrorKind::kBadRequest:
      return "bad_request";
    case ChatErrorKind::kNotFound:
      return "not_found";
    case ChatErrorKind::kRateLimited:
      return "rate_limited";
    case ChatErrorKind::kServer:
      return "server";
    case ChatErrorKind::kTimeout:
      return "timeout";
    case ChatErrorKind::kConnection:
      return "connection";
    case ChatErrorKind::kDeadline:
      return "deadline";
    case ChatErrorKind::kMalformedResponse:
      return "malformed_response";
    case ChatErrorKind::kReplayMiss:
      return "replay_miss";
    case ChatErrorKind::kInterrupted:
      return "interrupted";
    case ChatErrorKind::kTooLarge:
      return "answer_too_large";
  }
  return "unknown";
}

bool IsUnreachable(ChatErrorKind kind) {
  return kind == ChatErrorKind::kConnection || kind == ChatErrorKind::kTimeout ||
         kind == ChatErrorKind::kDeadline || kind == ChatErrorKind::kServer ||
         kind == ChatErrorKind::kRateLimited;
}

ChatError::ChatError(ChatErrorKind kind, const std::string& message, int http_status, int attempts)
    : std::runtime_error(message), kind_(kind), http_status_(http_status), attempts_(attempts) {}

std::vector<ChatOutcome> CompleteAll(ChatModel& model, const std::vector<ChatRequest>& requests,
                                     int max_in_flight) {
  std::vector<ChatOutcome> outcomes(requests.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < requests.size(); i = next++) {
      try {
        outcomes[i].response = model.Complete(requests[i]);
      } catch (const ChatError& e) {
        outcomes[i].error = e;
      } catch (const std::exception& e) {
        outcomes[i].error = ChatError(ChatErrorKind::kConfig, e.what());
      }
    }
  };
  size_t threads =
      std::min<size_t>(requests.size(), static_cast<size_t>(std::max(1, max_in_flight)));
  std::vector<std::thread> pool;
  for (size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return outcomes;
}

}  // namespace replan
