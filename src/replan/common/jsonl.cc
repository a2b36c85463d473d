#include "replan/common/jsonl.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "replan/common/files.h"

namespace replan {

bool JsonIsString(const nlohmann::json& v) { return v.is_string(); }
bool JsonIsBool(const nlohmann::json& v) { return v.is_boolean(); }
bool JsonIsNumber(const nlohmann::json& v) { return v.is_number() && std::isfinite(v.get<double>()); }
bool JsonIsCount(const nlohmann::json& v) {
  return v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0);
}
bool JsonIsInteger(const nlohmann::json& v) { return v.is_number_integer(); }
bool JsonIsObject(const nlohmann::json& v) { return v.is_object(); }
bool JsonIsArray(const nlohmann::json& v) { return v.is_array(); }
namespace fs = std::filesystem;

namespace {

std::runtime_error WriteError(const fs::path& file, const char* what) {
  return std::runtime_error("cannot " + std::string(what) + " '" + file.string() +
                            "': " + std::strerror(errno));
}

// The length of `fd`'s content up to and including its last '\n' (0 when it has none).
off_t CompleteLength(int fd) {
  struct stat st {};
  if (fstat(fd, &st) != 0) return -1;
  off_t end = st.st_size;
  char buffer[4096];
  while (end > 0) {
    const off_t start = end > static_cast<off_t>(sizeof buffer) ? end - sizeof buffer : 0;
    const ssize_t n = pread(fd, buffer, static_cast<size_t>(end - start), start);
    if (n != end - start) return -1;
    for (ssize_t i = n; i > 0; --i) {
      if (buffer[i - 1] == '\n') return start + i;
    }
    end = start;
  }
  return 0;
}

// Under the caller's lock: truncates `fd` after its last '\n'.
bool DropTail(int fd, bool& dropped) {
  struct stat st {};
  if (fstat(fd, &st) != 0) return false;
  const off_t complete = CompleteLength(fd);
  if (complete < 0) return false;
  dropped = complete < st.st_size;
  return !dropped || ftruncate(fd, complete) == 0;
}

}  // namespace

std::string DumpJson(const nlohmann::json& value, int indent) {
  return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool DropIncompleteLastLine(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDWR);
  if (fd < 0) {
    if (errno == ENOENT) return false;
    throw WriteError(file, "open");
  }
  flock(fd, LOCK_EX);
  bool dropped = false;
  const bool ok = DropTail(fd, dropped);
  ::close(fd);  // releases the lock
  if (!ok) throw WriteError(file, "repair");
  return dropped;
}

void AppendJsonLine(const fs::path& file, const nlohmann::json& record) {
  const std::string line = DumpJson(record) + "\n";
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw WriteError(file, "write the records file");
  flock(fd, LOCK_EX);
  bool dropped = false;
  const bool ok = DropTail(fd, dropped) && WriteAll(fd, line) && fsync(fd) == 0;
  ::close(fd);
  if (!ok) throw WriteError(file, "append a whole record to");
}

JsonlWriter::JsonlWriter(const fs::path& file, bool sync) : file_(file), sync_(sync) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND, 0644);
  if (fd_ < 0) throw WriteError(file, "write");
}

JsonlWriter::~JsonlWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JsonlWriter::WriteLine(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) return;
  if (!WriteAll(fd_, line + "\n") || (sync_ && fdatasync(fd_) != 0)) throw WriteError(file_, "write");
}

void ForEachJsonLine(const fs::path& file,
                     const std::function<void(const nlohmann::json&, int line)>& fn) {
  std::ifstream in(file);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) fn(j, line_no);
  }
}

}  // namespace replan
