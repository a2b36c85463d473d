// Headless offscreen rendering of a MuJoCo model from its named cameras (EGL, no window).
//
// All Renderers in a process share one EGL display; each owns its own OpenGL context and makes it
// current for the length of each call, then releases it. A Renderer may therefore be used from any
// thread, but one Renderer must not be used from two threads at once. The model must outlive it.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "replan/sim/image.h"

namespace replan {

class Renderer {
 public:
  // Creates a context for `m` rendering `width` x `height` images. Throws InputError when the size
  // exceeds the model's <visual><global offwidth offheight>, std::runtime_error naming the EGL
  // call that failed when headless OpenGL is unavailable.
  Renderer(const mjModel* m, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Colour image from the named camera; throws InputError listing the cameras if unknown.
  RgbImage RenderRgb(const mjData* d, const std::string& camera_name);
  // Metric depth image from the named camera.
  DepthImage RenderDepth(const mjData* d, const std::string& camera_name);
  // Colour and depth from one render pass (either output may be null).
  void RenderRgbDepth(const mjData* d, const std::string& camera_name, RgbImage* rgb,
                      DepthImage* depth);
  // Per-pixel object labels: `body_object_names[body_id]` names the object owning each body
  // ("" for none), e.g. Scene::BodyObjectNames().
  SegmentationImage RenderSegmentation(const mjData* d, const std::string& camera_name,
                                       const std::vector<std::string>& body_object_names);

  // The model's camera names, in id order.
  std::vector<std::string> CameraNames() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int CameraId(const std::string& camera_name) const;
  // Updates the scene from `d` for camera `camera_id` and renders it into the offscreen buffer.
  void Draw(const mjData* d, int camera_id, bool segmentation);

  const mjModel* model_;
  int width_;
  int height_;
  void* display_ = nullptr;  // EGLDisplay, shared by all Renderers
  void* context_ = nullptr;  // EGLContext, this Renderer's own
  mjvScene scene_;
  mjrContext con_;
  mjvOption option_;
  mjvCamera camera_;
  std::vector<uint8_t> rgb_buffer_;  // bottom-up rows, as OpenGL returns them
  std::vector<float> depth_buffer_;
};

}  // namespace replan
