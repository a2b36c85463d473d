// A scripted chat server on 127.0.0.1 for the client tests: it records every request and
// answers from a queue of replies.
#pragma once

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace replan::testing {

// One scripted answer.
struct Reply {
  Reply(int status_code = 200, std::string body_text = "",
        std::map<std::string, std::string> header_map = {}, double delay = 0.0)
      : status(status_code),
        body(std::move(body_text)),
        headers(std::move(header_map)),
        delay_s(delay) {}

  int status = 200;
  std::string body;
  std::map<std::string, std::string> headers;
  double delay_s = 0.0;  // Wait before answering (interrupted when the server stops).
};

// What the server received.
struct Received {
  std::string path;
  std::string body;
  std::map<std::string, std::string> headers;  // Lowercase names.
  double at_s = 0.0;                           // Seconds since the server started.

  // The body parsed as JSON.
  nlohmann::json Json() const { return nlohmann::json::parse(body); }
};

class FakeServer {
 public:
  // Listens on a free port of 127.0.0.1 until destroyed.
  FakeServer() : start_(std::chrono::steady_clock::now()) {
    server_.new_task_queue = [] { return new httplib::ThreadPool(16); };
    server_.Post(".*",
                 [this](const httplib::Request& req, httplib::Response& res) { Handle(req, res); });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    // stop() before the accept loop runs would be lost, so wait for it.
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  // Wakes delayed replies and stops the server.
  ~FakeServer() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    cv_.notify_all();
    server_.stop();
    thread_.join();
  }

  // Queues a reply; when the queue is empty the default reply is used.
  void Enqueue(Reply reply) {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(reply));
  }

  // Answers every request whose reply queue is empty from its content (a scripted model behind
  // HTTP); replaces the default reply.
  void SetHandler(std::function<Reply(const Received&)> handler) {
    std::lock_guard<std::mutex> lock(mutex_);
    handler_ = std::move(handler);
  }

  // The reply used when the queue is empty.
  void SetDefault(Reply reply) {
    std::lock_guard<std::mutex> lock(mutex_);
    default_ = std::move(reply);
  }

  // http://127.0.0.1:PORT
  std::string Url() const { return "http://127.0.0.1:" + std::to_string(port_); }

  // Every request so far, in arrival order.
  std::vector<Received> Requests() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_;
  }

  // Number of requests so far.
  size_t Count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_.size();
  }

  // The most requests that were being answered at the same time.
  int MaxInFlight() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return max_in_flight_;
  }

 private:
  void Handle(const httplib::Request& req, httplib::Response& res) {
    Reply reply;
    std::function<Reply(const Received&)> handler;
    Received request;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      Received r;
      r.path = req.path;
      r.body = req.body;
      for (const auto& [name, value] : req.headers) {
        std::string lower = name;
        std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
        r.headers[lower] = value;
      }
      r.at_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      received_.push_back(r);
      if (!queue_.empty()) {
        reply = queue_.front();
        queue_.pop_front();
      } else if (handler_) {
        handler = handler_;
        request = std::move(r);
      } else {
        reply = default_;
      }
      max_in_flight_ = std::max(max_in_flight_, ++in_flight_);
    }
    if (handler) reply = handler(request);  // outside the lock: handlers may take time
    if (reply.delay_s > 0) {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, std::chrono::duration<double>(reply.delay_s),
                   [this] { return stopping_; });
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --in_flight_;
    }
    res.status = reply.status;
    for (const auto& [name, value] : reply.headers) res.set_header(name.c_str(), value);
    res.set_content(reply.body, "application/json");
  }

  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
  std::deque<Reply> queue_;
  std::function<Reply(const Received&)> handler_;
  Reply default_{500, R"({"error":{"message":"no scripted reply","type":"api_error"}})", {}, 0.0};
  std::vector<Received> received_;
  int in_flight_ = 0;
  int max_in_flight_ = 0;
};

// A chat.completion body with one choice.
inline std::string OpenAiAnswer(const std::string& content,
                                const std::string& finish_reason = "stop",
                                const nlohmann::json& refusal = nullptr) {
  nlohmann::json body = {
      {"id", "chatcmpl-1"},
      {"object", "chat.completion"},
      {"model", "test-model"},
      {"choices",
       {{{"index", 0},
         {"message", {{"role", "assistant"}, {"content", content}, {"refusal", refusal}}},
         {"finish_reason", finish_reason}}}},
      {"usage", {{"prompt_tokens", 123}, {"completion_tokens", 20}, {"total_tokens", 143}}}};
  return body.dump();
}

// An Anthropic message body with one text block.
inline std::string AnthropicAnswer(const std::string& text,
                                   const std::string& stop_reason = "end_turn") {
  nlohmann::json body = {{"id", "msg_1"},
                         {"type", "message"},
                         {"role", "assistant"},
                         {"model", "claude-test"},
                         {"content", {{{"type", "text"}, {"text", text}}}},
                         {"stop_reason", stop_reason},
                         {"stop_sequence", nullptr},
                         {"usage", {{"input_tokens", 50}, {"output_tokens", 7}}}};
  return body.dump();
}

// An OpenAI-shaped error body.
inline std::string OpenAiError(const std::string& message, const std::string& type,
                               const std::string& code) {
  return nlohmann::json{
      {"error", {{"message", message}, {"type", type}, {"param", nullptr}, {"code", code}}}}
      .dump();
}

// A tiny valid PNG (1x1, red).
inline std::string TinyPng() {
  static const unsigned char kBytes[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
      0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x08,
      0xd7, 0x63, 0xf8, 0xcf, 0xc0, 0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0x18, 0xdd, 0x8d,
      0xb0, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  return std::string(reinterpret_cast<const char*>(kBytes), sizeof(kBytes));
}

}  // namespace replan::testing
