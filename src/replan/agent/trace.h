// The run's trace: one JSON object per line in <run dir>/trace.jsonl, flushed after every event,
// with images written beside it as PNG files the events reference by name. Every line is cleaned
// of secrets (registered values and anything shaped like a provider key) before it is written.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "replan/common/jsonl.h"

namespace replan {

class Trace {
 public:
  // Sees every event after it is written (e.g. the CLI's progress line).
  using Observer = std::function<void(const nlohmann::json& event)>;

  // Creates `run_dir` (and parents) and opens trace.jsonl in it, truncating an old one.
  // Throws std::runtime_error naming the path when it cannot.
  explicit Trace(std::filesystem::path run_dir);
  // A trace that writes nothing (tests, dry runs); events still reach the observer.
  Trace();

  // Adds a value that must never appear in the trace (e.g. an API key read from the environment).
  void AddSecret(const std::string& secret);
  // Sets the observer.
  void SetObserver(Observer observer);

  // Writes `event` with "seq" (0, 1, ...) and "time_s" (since the trace opened) added; "event"
  // should name its kind. Thread-safe; flushed before it returns.
  void Write(nlohmann::json event);
  // Writes `png` as img_<n>_<stem>.png beside the trace and returns that file name ("" when the
  // trace writes nothing). The same bytes again return the first file's name without a new file.
  std::string WriteImage(const std::string& png, const std::string& stem);

  const std::filesystem::path& run_dir() const { return run_dir_; }
  // Events written so far.
  int64_t events() const;

 private:
  std::string Clean(std::string text) const;

  std::filesystem::path run_dir_;
  std::unique_ptr<JsonlWriter> out_;  // whole lines, fsync'd
  bool enabled_ = false;
  std::vector<std::string> secrets_;  // besides key-shaped tokens, which are always removed
  Observer observer_;
  mutable std::mutex mutex_;
  int64_t seq_ = 0;
  int64_t images_ = 0;
  std::map<size_t, std::string> image_names_;  // by hash of the bytes
  double start_s_ = 0;
};

// `config` with every member whose name suggests a secret (key, token, secret, password,
// authorization, header) removed, recursively.
nlohmann::json WithoutSecrets(const nlohmann::json& config);

}  // namespace replan
