#include "replan/agent/trace.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <stdexcept>

#include "replan/llm/redact.h"

namespace replan {

namespace {

double NowS() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

bool SecretLike(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* word : {"key", "token", "secret", "password", "authorization", "header"}) {
    if (name.find(word) != std::string::npos) {
      // key_env names a variable, not its value; token counts are not secrets.
      if (name == "key_env" || name.find("tokens") != std::string::npos) return false;
      return true;
    }
  }
  return false;
}

}  // namespace

Trace::Trace(std::filesystem::path run_dir) : run_dir_(std::move(run_dir)), enabled_(true) {
  std::error_code ec;
  std::filesystem::create_directories(run_dir_, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create run folder '{}': {}",
                                               run_dir_.string(), ec.message()));
  out_ = std::make_unique<JsonlWriter>(run_dir_ / "trace.jsonl", /*sync=*/true);
  start_s_ = NowS();
}

Trace::Trace() : start_s_(NowS()) {}

void Trace::AddSecret(const std::string& secret) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (secret.size() >= 4) secrets_.push_back(secret);
}

void Trace::SetObserver(Observer observer) {
  std::lock_guard<std::mutex> lock(mutex_);
  observer_ = std::move(observer);
}

std::string Trace::Clean(std::string text) const {
  text = Redactor().Redact(std::move(text));
  for (const auto& secret : secrets_) text = Redactor(secret).Redact(std::move(text));
  return text;
}

void Trace::Write(nlohmann::json event) {
  Observer observer;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    event["seq"] = seq_++;
    event["time_s"] = NowS() - start_s_;
    // Invalid UTF-8 from a model must not make the line unwritable.
    std::string line = Clean(DumpJson(event));
    if (enabled_) out_->WriteLine(line);
    observer = observer_;
    if (observer) event = nlohmann::json::parse(line);
  }
  if (observer) observer(event);
}

std::string Trace::WriteImage(const std::string& png, const std::string& stem) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!enabled_) return "";
  size_t hash = std::hash<std::string>{}(png);
  if (auto it = image_names_.find(hash); it != image_names_.end()) return it->second;
  std::string name = fmt::format("img_{:04d}_{}.png", images_++, stem);
  std::ofstream file(run_dir_ / name, std::ios::binary | std::ios::trunc);
  file.write(png.data(), static_cast<std::streamsize>(png.size()));
  if (!file) throw std::runtime_error(fmt::format("cannot write '{}'", (run_dir_ / name).string()));
  image_names_[hash] = name;
  return name;
}

int64_t Trace::events() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return seq_;
}

nlohmann::json WithoutSecrets(const nlohmann::json& config) {
  if (config.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, value] : config.items()) {
      if (!SecretLike(name)) out[name] = WithoutSecrets(value);
    }
    return out;
  }
  if (config.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : config) out.push_back(WithoutSecrets(v));
    return out;
  }
  return config;
}

}  // namespace replan
