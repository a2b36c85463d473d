// Records a World as MP4 from one camera while the motion controller runs: a frame every
// `stride` control steps, so the video plays at `fps` frames per simulated second and costs a
// small part of the run. Counts the wall time it spends rendering and handing frames to ffmpeg.
#pragma once

#include <memory>
#include <string>

#include "replan/sim/renderer.h"
#include "replan/sim/video_writer.h"
#include "replan/sim/world.h"

namespace replan {

class VideoRecorder {
 public:
  // `control_dt`: simulated seconds between two calls of OnControlStep; `fps` <= 0 or above
  // 1/control_dt: a frame every control step. Writes the first frame (the World as it is now).
  // Throws what Renderer and VideoWriter throw (bad size, no EGL, no ffmpeg).
  VideoRecorder(const World& world, const std::string& path, const std::string& camera,
                double control_dt, double fps, int width = 640, int height = 480);

  // Call after every control step; renders a frame every `stride()` calls.
  void OnControlStep(const World& world);
  // Finishes the file (idempotent); throws std::runtime_error when ffmpeg failed.
  void Close();

  int stride() const { return stride_; }
  int frames() const { return writer_->frames(); }
  double fps() const { return fps_; }
  double render_s() const { return render_s_; }  // wall time spent on frames and closing
  const std::string& path() const { return writer_->path(); }

 private:
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<VideoWriter> writer_;
  std::string camera_;
  int stride_ = 1;
  double fps_ = 0;
  int calls_ = 0;
  double render_s_ = 0;
};

}  // namespace replan
