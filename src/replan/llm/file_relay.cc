#include "replan/llm/file_relay.h"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <thread>

#include "replan/common/files.h"
#include "replan/llm/structured.h"

namespace replan {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

// Writes `text` to `path` whole (a reader never sees half a request); a failure is the relay's
// configuration error.
void WriteWhole(const fs::path& path, const std::string& text) {
  try {
    WriteFileWhole(path, text);
  } catch (const std::runtime_error& e) {
    throw ChatError(ChatErrorKind::kConfig, e.what());
  }
}

// The number past the highest req-N.json already in `dir`.
int NextNumber(const fs::path& dir) {
  int highest = 0;
  const std::regex name("req-([0-9]{1,9})\\.json");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (std::regex_match(file, m, name)) highest = std::max(highest, std::stoi(m[1]));
  }
  return highest + 1;
}

}  // namespace

std::string WriteReadableRequest(const ChatRequest& request, const fs::path& dir, const std::string& stem,
                                 json* messages_out, bool full_image_paths) {
  json messages = json::array();
  std::string readable = fmt::format("# Request {}{}\n\n", stem, request.tag.empty() ? "" : " (" + request.tag + ")");
  if (!request.system.empty()) readable += "## System\n\n" + request.system + "\n\n";
  int images = 0;
  for (const auto& m : request.messages) {
    const std::string role = m.role == ChatMessage::Role::kUser ? "user" : "assistant";
    json content = json::array();
    readable += "## " + role + "\n\n";
    for (const auto& part : m.parts) {
      if (part.kind == ContentPart::Kind::kText) {
        content.push_back({{"type", "text"}, {"text", part.text}});
        readable += part.text + "\n\n";
      } else {
        const std::string ext = part.media_type == "image/jpeg" ? "jpg"
                                : part.media_type == "image/webp" ? "webp"
                                : part.media_type == "image/gif"  ? "gif"
                                                                  : "png";
        const std::string file = fmt::format("{}-img-{}.{}", stem, ++images, ext);
        WriteWhole(dir / file, part.image_bytes);
        content.push_back({{"type", "image"}, {"file", file}, {"media_type", part.media_type}});
        readable += "[image: " + (full_image_paths ? (dir / file).string() : file) + "]\n\n";
      }
    }
    messages.push_back({{"role", role}, {"content", content}});
  }
  if (request.json_schema) {
    readable += "## Answer format\n\nJSON following this schema (bare, or in a ```json block):\n\n```json\n" +
                request.json_schema->schema.dump(2) + "\n```\n\n";
  }
  if (messages_out) *messages_out = std::move(messages);
  return readable;
}

// The answer text as a response to `request`: JSON parsed against its schema, if it has one.
ChatResponse ResponseFor(const ChatRequest& request, std::string text, const std::string& model,
                         const std::string& id, Clock::time_point start) {
  ChatResponse r;
  r.text = std::move(text);
  r.model = model;
  r.request_id = id;
  r.structured_mode = request.json_schema ? "prompt" : "";
  if (request.json_schema) r.json_error = ParseStructuredAnswer(r.text, request.json_schema->schema, &r.json);
  r.usage.latency_s = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

FileRelayChatModel::FileRelayChatModel(fs::path dir, double timeout_s, const std::atomic<bool>* stop)
    : dir_(std::move(dir)), timeout_s_(timeout_s), stop_(stop) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (!fs::is_directory(dir_)) {
    throw ChatError(ChatErrorKind::kConfig, "files: cannot create the relay folder '" + dir_.string() + "'");
  }
  if (timeout_s_ <= 0) throw ChatError(ChatErrorKind::kConfig, "files: timeout_s must be positive");
  next_ = NextNumber(dir_);
}

ChatResponse FileRelayChatModel::Complete(const ChatRequest& request) {
  const auto start = Clock::now();
  const int n = next_++;
  const std::string stem = fmt::format("req-{}", n);
  const fs::path answer = dir_ / fmt::format("ans-{}.txt", n);

  json messages;
  std::string readable = WriteReadableRequest(request, dir_, stem, &messages);
  json req = {{"id", n},
              {"tag", request.tag},
              {"system", request.system},
              {"messages", messages},
              {"temperature", request.temperature},
              {"max_tokens", request.max_tokens},
              {"answer_file", answer.filename().string()}};
  if (request.json_schema) {
    req["json_schema"] = {{"name", request.json_schema->name}, {"schema", request.json_schema->schema}};
  }
  readable += "## Answer\n\nWrite the answer to `" + answer.filename().string() + "` in this folder.\n";
  WriteWhole(dir_ / (stem + ".md"), readable);
  WriteWhole(dir_ / (stem + ".json"), req.dump(2, ' ', false, json::error_handler_t::replace) + "\n");

  double limit = timeout_s_;
  if (request.deadline_s > 0) limit = std::min(limit, request.deadline_s);
  std::uintmax_t last_size = static_cast<std::uintmax_t>(-1);
  auto stable_since = Clock::now();
  for (;;) {
    const double waited = std::chrono::duration<double>(Clock::now() - start).count();
    if (stop_ && stop_->load()) {
      throw ChatError(ChatErrorKind::kInterrupted, fmt::format("stopped (interrupted) while waiting for {}", answer.string()));
    }
    if (waited > limit) {
      throw ChatError(ChatErrorKind::kTimeout,
                      fmt::format("no answer in {} after {:.0f} s (the relay's timeout_s)", answer.string(), limit));
    }
    std::error_code ec;
    const auto size = fs::file_size(answer, ec);
    if (!ec) {
      if (size != last_size) {
        last_size = size;
        stable_since = Clock::now();
      } else if (std::chrono::duration<double>(Clock::now() - stable_since).count() >= 0.5) {
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::ifstream in(answer, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return ResponseFor(request, text.str(), Name(), stem, start);
}

TerminalChatModel::TerminalChatModel(fs::path image_dir, std::istream& in, std::ostream& out)
    : image_dir_(std::move(image_dir)), in_(in), out_(out) {
  std::error_code ec;
  fs::create_directories(image_dir_, ec);
  if (!fs::is_directory(image_dir_)) {
    throw ChatError(ChatErrorKind::kConfig, "human: cannot create the image folder '" + image_dir_.string() + "'");
  }
}

ChatResponse TerminalChatModel::Complete(const ChatRequest& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto start = Clock::now();
  const std::string stem = fmt::format("req-{}", next_++);
  out_ << "\n" << WriteReadableRequest(request, image_dir_, stem, nullptr, true)
       << "## Your answer (end with a line holding only \".\")\n" << std::flush;
  std::string text;
  bool ended = false;
  for (std::string line; std::getline(in_, line);) {
    if (line == ".") {
      ended = true;
      break;
    }
    text += line + "\n";
  }
  if (!ended && text.empty()) throw ChatError(ChatErrorKind::kConnection, "human: the input ended before an answer");
  return ResponseFor(request, text, Name(), stem, start);
}

}  // namespace replan
