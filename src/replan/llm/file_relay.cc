#include "replan/llm/file_relay.h"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "replan/llm/structured.h"

namespace replan {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

// Writes `text` to `path` whole: to a temporary name first, then renamed into place.
void WriteWhole(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ChatError(ChatErrorKind::kConfig, "cannot write '" + tmp.string() + "'");
    out << text;
    if (!out) throw ChatError(ChatErrorKind::kConfig, "cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, path);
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

  json messages = json::array();
  std::string readable = fmt::format("# Request {}{}\n\n", n, request.tag.empty() ? "" : " (" + request.tag + ")");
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
        WriteWhole(dir_ / file, part.image_bytes);
        content.push_back({{"type", "image"}, {"file", file}, {"media_type", part.media_type}});
        readable += "[image: " + file + "]\n\n";
      }
    }
    messages.push_back({{"role", role}, {"content", content}});
  }
  json req = {{"id", n},
              {"tag", request.tag},
              {"system", request.system},
              {"messages", messages},
              {"temperature", request.temperature},
              {"max_tokens", request.max_tokens},
              {"answer_file", answer.filename().string()}};
  if (request.json_schema) {
    req["json_schema"] = {{"name", request.json_schema->name}, {"schema", request.json_schema->schema}};
    readable += "## Answer format\n\nJSON following this schema (bare, or in a ```json block):\n\n```json\n" +
                request.json_schema->schema.dump(2) + "\n```\n\n";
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
      throw ChatError(ChatErrorKind::kDeadline, fmt::format("stopped while waiting for {}", answer.string()));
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
  ChatResponse r;
  r.text = text.str();
  r.model = Name();
  r.request_id = stem;
  r.structured_mode = request.json_schema ? "prompt" : "";
  if (request.json_schema) r.json_error = ParseStructuredAnswer(r.text, request.json_schema->schema, &r.json);
  r.usage.latency_s = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace replan
