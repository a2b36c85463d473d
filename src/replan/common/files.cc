#include "replan/common/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace replan {

namespace fs = std::filesystem;

bool WriteAll(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

fs::path WriteTemporaryBeside(const fs::path& path, const std::string& text, mode_t mode) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::string temp = (dir / ("." + path.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(temp.data());
  if (fd < 0) {
    throw std::runtime_error("cannot write into '" + dir.string() + "': " + std::strerror(errno));
  }
  bool written = fchmod(fd, mode) == 0 && WriteAll(fd, text);
  const int saved = errno;
  written = close(fd) == 0 && written;
  if (!written) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw std::runtime_error("cannot write '" + path.string() + "': " + std::strerror(saved));
  }
  return temp;
}

void WriteFileWhole(const fs::path& path, const std::string& text, mode_t mode) {
  const fs::path temp = WriteTemporaryBeside(path, text, mode);
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw std::runtime_error("cannot write '" + path.string() + "': " + ec.message());
  }
}

}  // namespace replan
