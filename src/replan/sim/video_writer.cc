#include "replan/sim/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "replan/common/error.h"

extern char** environ;

namespace replan {
namespace {

// The first executable `name` on PATH, or "".
std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

// Writes all of `data`, with SIGPIPE blocked on this thread so a dead reader gives EPIPE instead
// of killing the process. Returns 0, or the errno of the failed write.
int WriteAll(int fd, const uint8_t* data, size_t size) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  int error = 0;
  while (size > 0) {
    ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : EPIPE;
      break;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  if (error != 0) {
    // Consume the SIGPIPE this thread raised so it is not delivered once unblocked.
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) == SIGPIPE) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return error;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw InputError("video " + path + ": size " + std::to_string(width) + "x" +
                     std::to_string(height) + " must be positive and even (H.264 yuv420p)");
  }
  if (!(fps > 0 && fps <= 1000)) {
    throw InputError("video " + path + ": fps " + std::to_string(fps) + " must be in (0, 1000]");
  }
  const std::string ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    throw std::runtime_error("video " + path +
                             ": ffmpeg not found on PATH (install it: apt-get install ffmpeg)");
  }
  char log_template[] = "/tmp/replan-ffmpeg-XXXXXX";
  int log_fd = mkstemp(log_template);
  if (log_fd < 0) throw std::runtime_error("video " + path + ": cannot create ffmpeg log file");
  log_path_ = log_template;

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    close(log_fd);
    throw std::runtime_error("video " + path + ": pipe failed: " + std::strerror(errno));
  }
  std::ostringstream fps_text, size_text;
  fps_text << fps;
  size_text << width << "x" << height;
  std::vector<std::string> args = {ffmpeg,     "-nostdin",     "-hide_banner", "-loglevel",
                                   "error",    "-y",           "-f",           "rawvideo",
                                   "-pix_fmt", "rgb24",        "-s",           size_text.str(),
                                   "-r",       fps_text.str(), "-i",           "-",
                                   "-c:v",     "libx264",      "-preset",      "veryfast",
                                   "-pix_fmt", "yuv420p",
                                   path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  int rc = posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  close(log_fd);
  if (rc != 0) {
    close(fds[1]);
    pid_ = -1;
    unlink(log_path_.c_str());
    throw std::runtime_error("video " + path + ": cannot start " + ffmpeg + ": " +
                             std::strerror(rc));
  }
  pipe_fd_ = fds[1];
}

VideoWriter::~VideoWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

std::string VideoWriter::LogTail() const {
  std::ifstream in(log_path_);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (text.size() > 600) text = "..." + text.substr(text.size() - 600);
  return text.empty() ? "(no output)" : text;
}

void VideoWriter::AddFrame(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgb.size() != static_cast<size_t>(width_) * height_ * 3) {
    throw std::invalid_argument("video " + path_ + ": frame " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " does not match the video size " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (pipe_fd_ < 0) throw std::runtime_error("video " + path_ + ": AddFrame after Close");
  if (const int error = WriteAll(pipe_fd_, frame.rgb.data(), frame.rgb.size()); error != 0) {
    close(pipe_fd_);
    pipe_fd_ = -1;
    if (pid_ > 0) {
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
    std::string message = "video " + path_ + ": ffmpeg stopped accepting frames (" +
                          std::strerror(error) + "): " + LogTail();
    unlink(log_path_.c_str());
    throw std::runtime_error(message);
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (pipe_fd_ >= 0) {
    close(pipe_fd_);
    pipe_fd_ = -1;
  }
  if (pid_ <= 0) return;
  int status = 0;
  pid_t waited;
  do {
    waited = waitpid(pid_, &status, 0);
  } while (waited < 0 && errno == EINTR);
  pid_ = -1;
  const bool ok = waited > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::string message;
  if (!ok) message = "video " + path_ + ": ffmpeg failed: " + LogTail();
  unlink(log_path_.c_str());
  if (!ok) throw std::runtime_error(message);
}

}  // namespace replan
