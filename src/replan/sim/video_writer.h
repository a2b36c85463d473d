// Records RGB frames to an H.264 MP4 by piping raw frames to an ffmpeg child process.
#pragma once

#include <sys/types.h>

#include <string>

#include "replan/sim/image.h"

namespace replan {

class VideoWriter {
 public:
  // Starts ffmpeg writing `path` at `fps` frames per second. Width and height must be even
  // (yuv420p). Throws InputError for a bad size or fps, std::runtime_error when ffmpeg is not on
  // PATH or cannot be started.
  VideoWriter(const std::string& path, int width, int height, double fps);
  // Closes the video if still open; errors are logged, not thrown.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame of the writer's size; throws std::runtime_error (with ffmpeg's last output)
  // if ffmpeg has exited.
  void AddFrame(const RgbImage& frame);
  // Finishes the file and waits for ffmpeg; throws std::runtime_error if it failed. Idempotent.
  void Close();

  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  // ffmpeg's last lines of output, for error messages.
  std::string LogTail() const;

  std::string path_;
  int width_;
  int height_;
  int frames_ = 0;
  int pipe_fd_ = -1;      // write end of ffmpeg's stdin
  pid_t pid_ = -1;        // ffmpeg's process id, -1 once reaped
  std::string log_path_;  // ffmpeg's stderr, removed on Close
};

}  // namespace replan
