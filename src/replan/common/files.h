// Files written whole: a reader (or a process killed mid-write) never sees half of one.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>

namespace replan {

// Writes all of `text` to the file descriptor `fd`, retrying short and interrupted writes;
// false when a write fails (errno says why).
bool WriteAll(int fd, const std::string& text);

// Writes `text` into a new, uniquely named temporary file in the folder of `path` with
// permissions `mode` and returns its name; the caller renames or links it into place (and
// removes it if it does not). Throws std::runtime_error naming the file when it cannot be
// written.
std::filesystem::path WriteTemporaryBeside(const std::filesystem::path& path,
                                           const std::string& text, mode_t mode = 0644);

// Writes `text` to `path` whole: a temporary file beside it, renamed into place (replacing
// what was there). Throws std::runtime_error naming the file when it cannot be written.
void WriteFileWhole(const std::filesystem::path& path, const std::string& text,
                    mode_t mode = 0644);

}  // namespace replan
