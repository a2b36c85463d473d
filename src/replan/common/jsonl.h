// Writing JSON text that is always valid, and JSONL files whose lines are always whole.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <mutex>
#include <string>

namespace replan {

// `value` as JSON text; bytes that are not valid UTF-8 in its strings become U+FFFD instead of
// making nlohmann::json throw. indent < 0: one line.
std::string DumpJson(const nlohmann::json& value, int indent = -1);

// Cuts an incomplete last line (text after the last '\n', left by a writer killed mid-line)
// off `file`; returns whether there was one. A missing file has none.
bool DropIncompleteLastLine(const std::filesystem::path& file);

// Type checks for the fields of records read back from a file that may have been edited or
// written by something else, so a reader refuses a wrong type instead of meeting it later.
// JsonIsNumber: finite; JsonIsCount: an integer >= 0.
bool JsonIsString(const nlohmann::json& v);
bool JsonIsBool(const nlohmann::json& v);
bool JsonIsNumber(const nlohmann::json& v);
bool JsonIsCount(const nlohmann::json& v);
bool JsonIsInteger(const nlohmann::json& v);
bool JsonIsObject(const nlohmann::json& v);
bool JsonIsArray(const nlohmann::json& v);

// Calls `fn` with each line of `file` that is JSON and its 1-based line number, in order;
// lines that are not (a write cut short, an empty line) are skipped. A missing file has none.
void ForEachJsonLine(const std::filesystem::path& file,
                     const std::function<void(const nlohmann::json&, int line)>& fn);

// Appends `record` to `file` as one complete line: under an exclusive lock on the file, an
// incomplete last line is dropped, the line is written with a single write() and fsync'd.
// Throws std::runtime_error when the file cannot be written.
void AppendJsonLine(const std::filesystem::path& file, const nlohmann::json& record);

// A JSONL file written line by line (a trace): truncated when opened; each line goes out with a
// single write() of the complete line, so a reader or a kill never sees half a line followed
// by the next one. `sync` also fsyncs every line.
class JsonlWriter {
 public:
  JsonlWriter() = default;
  // Throws std::runtime_error when `file` cannot be created.
  explicit JsonlWriter(const std::filesystem::path& file, bool sync = false);
  ~JsonlWriter();
  JsonlWriter(const JsonlWriter&) = delete;
  JsonlWriter& operator=(const JsonlWriter&) = delete;

  bool is_open() const { return fd_ >= 0; }
  // Writes `line` (without its '\n', which is added); throws std::runtime_error on failure.
  void WriteLine(const std::string& line);
  void Write(const nlohmann::json& record) { WriteLine(DumpJson(record)); }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  bool sync_ = false;
  std::mutex mutex_;
};

}  // namespace replan
