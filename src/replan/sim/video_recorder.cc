#include "replan/sim/video_recorder.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace replan {

namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

VideoRecorder::VideoRecorder(const World& world, const std::string& path, const std::string& camera,
                             double control_dt, double fps, int width, int height)
    : camera_(camera) {
  const auto start = std::chrono::steady_clock::now();
  stride_ = fps > 0 ? std::max(1, static_cast<int>(std::lround(1.0 / (fps * control_dt)))) : 1;
  fps_ = 1.0 / (stride_ * control_dt);
  renderer_ = std::make_unique<Renderer>(world.model(), width, height);
  writer_ = std::make_unique<VideoWriter>(path, width, height, fps_);
  writer_->AddFrame(renderer_->RenderRgb(world.data(), camera_));
  render_s_ += SecondsSince(start);
}

void VideoRecorder::OnControlStep(const World& world) {
  if (++calls_ % stride_ != 0) return;
  const auto start = std::chrono::steady_clock::now();
  writer_->AddFrame(renderer_->RenderRgb(world.data(), camera_));
  render_s_ += SecondsSince(start);
}

void VideoRecorder::Close() {
  const auto start = std::chrono::steady_clock::now();
  writer_->Close();
  render_s_ += SecondsSince(start);
}

}  // namespace replan
