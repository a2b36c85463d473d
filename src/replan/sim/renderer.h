// Headless offscreen rendering of a MuJoCo model from its named cameras (EGL, no window).
//
// All Renderers in a process share one EGL display; each owns its own OpenGL context and makes it
// current for the length of each call, then releases it. A Renderer may therefore be used from any
// thread, but one Renderer must not be used from two threads at once. The model must outlive it.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "replan/sim/image.h"

namespace replan {

// An explicit pinhole camera to render from instead of a model camera: a pose that need not be
// any camera's of the model (a jittered copy of one, say) and an image size.
struct RenderCamera {
  std::array<double, 3> pos{};  // optical centre, world frame (m)
  // Camera-to-world rotation, row-major (MuJoCo's cam_xmat convention): its columns are the
  // camera's x (right), y (up) and z (backwards: the camera looks along -z) in the world frame.
  std::array<double, 9> rot{1, 0, 0, 0, 1, 0, 0, 0, 1};
  double fovy_deg = 45;          // vertical field of view; pixels are square
  int width = 0, height = 0;     // image size, px; 0: the Renderer's size. At most that size.
};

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

  // The pose and field of view of the named camera in `d` (needs its cam_xpos / cam_xmat, i.e.
  // mj_kinematics + mj_camlight), at this Renderer's size; throws InputError if unknown.
  RenderCamera CameraOf(const mjData* d, const std::string& camera_name) const;
  // As above, from an explicit camera: the images are camera.width x camera.height (0: this
  // Renderer's size) and show exactly what a pinhole camera at that pose would (the same
  // projection and clip planes as a model camera; depth is along the optical axis). Throws
  // InputError when the size exceeds the Renderer's.
  void RenderRgbDepth(const mjData* d, const RenderCamera& camera, RgbImage* rgb,
                      DepthImage* depth);
  // Per-pixel labels from an explicit camera: `body_labels[body_id]` labels each body ("" for
  // none); any per-body labelling works (objects, an articulation's moving part, ...).
  SegmentationImage RenderSegmentation(const mjData* d, const RenderCamera& camera,
                                       const std::vector<std::string>& body_labels);

  // The model's camera names, in id order.
  std::vector<std::string> CameraNames() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int CameraId(const std::string& camera_name) const;
  // The size `camera` asks for (0: the Renderer's); throws InputError when it does not fit.
  std::array<int, 2> SizeOf(const RenderCamera& camera) const;
  // Updates the scene from `d` for camera `camera_id`, or for `pose` when it is not null (then
  // the scene's GL cameras are overwritten with it), and renders a w x h image into the
  // offscreen buffer.
  void Draw(const mjData* d, int camera_id, const RenderCamera* pose, bool segmentation, int w,
            int h);
  // Colour / depth of the last w x h Draw (either may be null).
  void Read(int w, int h, RgbImage* rgb, DepthImage* depth);
  // Draws `pose` (or camera `camera_id`) with segmentation colours and labels the pixels.
  SegmentationImage Segment(const mjData* d, int camera_id, const RenderCamera* pose, int w,
                            int h, const std::vector<std::string>& body_labels);

  const mjModel* model_;
  int width_;
  int height_;
  void* display_ = nullptr;  // EGLDisplay, shared by all Renderers
  void* context_ = nullptr;  // EGLContext, this Renderer's own
  mjvScene scene_;
  mjrContext con_;
  mjvOption option_;
  mjvCamera camera_;       // fixed: a model camera
  mjvCamera free_camera_;  // for explicit poses: updates the scene, then its GL cameras are set
  std::vector<uint8_t> rgb_buffer_;  // bottom-up rows, as OpenGL returns them
  std::vector<float> depth_buffer_;
};

}  // namespace replan
