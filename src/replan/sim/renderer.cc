#include "replan/sim/renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

#include "replan/common/error.h"
#include "replan/sim/mujoco_errors.h"

namespace replan {
namespace {

std::string EglErrorText(const char* call) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04X", eglGetError());
  return std::string("headless rendering unavailable: ") + call + " failed (EGL error " + code +
         "); a Mesa EGL driver (libegl1, libgl1-mesa-dri) is needed";
}

// The one EGL display of the process, initialised on first use and kept for the process's life
// (terminating it would destroy every other Renderer's context).
EGLDisplay SharedDisplay() {
  static std::mutex mutex;
  static EGLDisplay display = EGL_NO_DISPLAY;
  std::lock_guard<std::mutex> lock(mutex);
  if (display != EGL_NO_DISPLAY) return display;
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) {
    throw std::runtime_error(EglErrorText("eglGetProcAddress(\"eglGetPlatformDisplayEXT\")"));
  }
  EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY) {
    throw std::runtime_error(
        EglErrorText("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)"));
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(d, &major, &minor)) throw std::runtime_error(EglErrorText("eglInitialize"));
  display = d;
  return display;
}

EGLContext CreateContext(EGLDisplay display) {
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_ALPHA_SIZE,
                                      8,
                                      EGL_DEPTH_SIZE,
                                      24,
                                      EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count < 1) {
    throw std::runtime_error(EglErrorText("eglChooseConfig (pbuffer, OpenGL, RGBA8, depth 24)"));
  }
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(EglErrorText("eglBindAPI(OpenGL)"));
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) throw std::runtime_error(EglErrorText("eglCreateContext"));
  return context;
}

// Makes a context current on this thread for one scope, then restores whatever was current
// before, so the context is free for another thread between calls.
class CurrentContext {
 public:
  CurrentContext(EGLDisplay display, EGLContext context)
      : previous_display_(eglGetCurrentDisplay()), previous_context_(eglGetCurrentContext()) {
    if (previous_context_ == context) {
      previous_display_ = EGL_NO_DISPLAY;  // already current: nothing to restore
      return;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      throw std::runtime_error(EglErrorText("eglMakeCurrent") +
                               " (is this Renderer in use on another thread?)");
    }
    display_ = display;
  }
  ~CurrentContext() {
    if (display_ == EGL_NO_DISPLAY) return;
    if (previous_display_ != EGL_NO_DISPLAY && previous_context_ != EGL_NO_CONTEXT) {
      eglMakeCurrent(previous_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, previous_context_);
    } else {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
  }
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLDisplay previous_display_;
  EGLContext previous_context_;
};

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

}  // namespace

Renderer::Renderer(const mjModel* m, int width, int height)
    : model_(m), width_(width), height_(height) {
  if (m == nullptr) throw std::invalid_argument("Renderer: null model");
  const int max_w = m->vis.global.offwidth, max_h = m->vis.global.offheight;
  if (width <= 0 || height <= 0 || width > max_w || height > max_h) {
    throw InputError("render size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is outside the model's offscreen buffer " + std::to_string(max_w) + "x" +
                     std::to_string(max_h) + " (raise <visual><global offwidth offheight>)");
  }
  display_ = SharedDisplay();
  context_ = CreateContext(display_);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&con_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FIXED;
  mjv_defaultCamera(&free_camera_);
  free_camera_.type = mjCAMERA_FREE;
  {
    CurrentContext current(display_, context_);
    // MuJoCo's errors (e.g. no framebuffer of the model's offscreen size) become exceptions.
    MujocoErrorContext mujoco(ModelDescription(m));
    try {
      mjv_makeScene(m, &scene_, std::max(2000, 4 * m->ngeom));
      mjr_makeContext(m, &con_, mjFONTSCALE_150);
    } catch (const MujocoError&) {
      mjr_freeContext(&con_);
      mjv_freeScene(&scene_);
      eglDestroyContext(display_, context_);
      throw;
    }
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    if (con_.currentBuffer != mjFB_OFFSCREEN) {
      mjr_freeContext(&con_);
      mjv_freeScene(&scene_);
      eglDestroyContext(display_, context_);
      throw std::runtime_error("headless rendering unavailable: no offscreen framebuffer");
    }
  }
  rgb_buffer_.resize(static_cast<size_t>(width) * height * 3);
  depth_buffer_.resize(static_cast<size_t>(width) * height);
}

Renderer::~Renderer() {
  {
    CurrentContext current(display_, context_);
    mjr_freeContext(&con_);
  }
  mjv_freeScene(&scene_);
  eglDestroyContext(display_, context_);
}

std::vector<std::string> Renderer::CameraNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < model_->ncam; ++i) {
    const char* name = mj_id2name(model_, mjOBJ_CAMERA, i);
    names.push_back(name ? name : "camera" + std::to_string(i));
  }
  return names;
}

int Renderer::CameraId(const std::string& camera_name) const {
  int id = mj_name2id(model_, mjOBJ_CAMERA, camera_name.c_str());
  if (id < 0) {
    throw InputError("unknown camera '" + camera_name +
                     "'; valid cameras: " + JoinNames(CameraNames()));
  }
  return id;
}

RenderCamera Renderer::CameraOf(const mjData* d, const std::string& camera_name) const {
  const int id = CameraId(camera_name);
  RenderCamera camera;
  for (int i = 0; i < 3; ++i) camera.pos[i] = d->cam_xpos[3 * id + i];
  for (int i = 0; i < 9; ++i) camera.rot[i] = d->cam_xmat[9 * id + i];
  camera.fovy_deg = model_->cam_fovy[id];
  camera.width = width_;
  camera.height = height_;
  return camera;
}

std::array<int, 2> Renderer::SizeOf(const RenderCamera& camera) const {
  const int w = camera.width > 0 ? camera.width : width_;
  const int h = camera.height > 0 ? camera.height : height_;
  if (w > width_ || h > height_) {
    throw InputError("render size " + std::to_string(w) + "x" + std::to_string(h) +
                     " exceeds the renderer's " + std::to_string(width_) + "x" +
                     std::to_string(height_));
  }
  return {w, h};
}

void Renderer::Draw(const mjData* d, int camera_id, const RenderCamera* pose, bool segmentation,
                    int w, int h) {
  scene_.flags[mjRND_SEGMENT] = segmentation;
  scene_.flags[mjRND_IDCOLOR] = segmentation;
  // mjv_updateScene takes mjData* but only reads it when no perturbation is given.
  if (pose == nullptr) {
    camera_.fixedcamid = camera_id;
    mjv_updateScene(model_, const_cast<mjData*>(d), &option_, nullptr, &camera_, mjCAT_ALL,
                    &scene_);
  } else {
    mjv_updateScene(model_, const_cast<mjData*>(d), &option_, nullptr, &free_camera_, mjCAT_ALL,
                    &scene_);
    // The GL cameras exactly as mjv_updateCamera sets them for a fixed camera (both eyes alike:
    // no stereo), with the clip planes it chose.
    const auto& r = pose->rot;
    const float top = static_cast<float>(scene_.camera[0].frustum_near *
                                         std::tan(0.5 * pose->fovy_deg * M_PI / 180.0));
    for (mjvGLCamera& c : scene_.camera) {
      for (int i = 0; i < 3; ++i) {
        c.pos[i] = static_cast<float>(pose->pos[i]);
        c.forward[i] = static_cast<float>(-r[3 * i + 2]);
        c.up[i] = static_cast<float>(r[3 * i + 1]);
      }
      c.frustum_center = 0;
      c.frustum_top = top;
      c.frustum_bottom = -top;
    }
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjr_render(mjrRect{0, 0, w, h}, &scene_, &con_);
}

void Renderer::Read(int w, int h, RgbImage* rgb, DepthImage* depth) {
  mjr_readPixels(rgb ? rgb_buffer_.data() : nullptr, depth ? depth_buffer_.data() : nullptr,
                 mjrRect{0, 0, w, h}, &con_);
}

namespace {

// Flips the bottom-up buffers of a w x h read into top-down images, depth made metric.
void FillImages(const mjModel* m, int w, int h, const std::vector<uint8_t>& rgb_buffer,
                const std::vector<float>& depth_buffer, RgbImage* rgb, DepthImage* depth) {
  const size_t row = static_cast<size_t>(w);
  if (rgb != nullptr) {
    rgb->width = w;
    rgb->height = h;
    rgb->rgb.resize(row * h * 3);
    for (int y = 0; y < h; ++y) {
      std::copy_n(&rgb_buffer[(h - 1 - y) * row * 3], row * 3, &rgb->rgb[y * row * 3]);
    }
  }
  if (depth != nullptr) {
    // The z-buffer is non-linear in [0, 1]; invert the perspective projection with the clip
    // planes MuJoCo used (scaled by the model's extent).
    const double extent = m->stat.extent;
    const double near = m->vis.map.znear * extent, far = m->vis.map.zfar * extent;
    depth->width = w;
    depth->height = h;
    depth->far_m = static_cast<float>(far);
    depth->depth_m.resize(row * h);
    for (int y = 0; y < h; ++y) {
      const float* src = &depth_buffer[(h - 1 - y) * row];
      float* dst = &depth->depth_m[y * row];
      for (size_t x = 0; x < row; ++x) {
        dst[x] = static_cast<float>(near / (1.0 - src[x] * (1.0 - near / far)));
      }
    }
  }
}

}  // namespace

void Renderer::RenderRgbDepth(const mjData* d, const std::string& camera_name, RgbImage* rgb,
                              DepthImage* depth) {
  const int camera_id = CameraId(camera_name);
  {
    CurrentContext current(display_, context_);
    Draw(d, camera_id, nullptr, false, width_, height_);
    Read(width_, height_, rgb, depth);
  }
  FillImages(model_, width_, height_, rgb_buffer_, depth_buffer_, rgb, depth);
}

void Renderer::RenderRgbDepth(const mjData* d, const RenderCamera& camera, RgbImage* rgb,
                              DepthImage* depth) {
  const auto [w, h] = SizeOf(camera);
  {
    CurrentContext current(display_, context_);
    Draw(d, -1, &camera, false, w, h);
    Read(w, h, rgb, depth);
  }
  FillImages(model_, w, h, rgb_buffer_, depth_buffer_, rgb, depth);
}

RgbImage Renderer::RenderRgb(const mjData* d, const std::string& camera_name) {
  RgbImage rgb;
  RenderRgbDepth(d, camera_name, &rgb, nullptr);
  return rgb;
}

DepthImage Renderer::RenderDepth(const mjData* d, const std::string& camera_name) {
  DepthImage depth;
  RenderRgbDepth(d, camera_name, nullptr, &depth);
  return depth;
}

SegmentationImage Renderer::RenderSegmentation(const mjData* d, const std::string& camera_name,
                                               const std::vector<std::string>& body_object_names) {
  const int camera_id = CameraId(camera_name);
  return Segment(d, camera_id, nullptr, width_, height_, body_object_names);
}

SegmentationImage Renderer::RenderSegmentation(const mjData* d, const RenderCamera& camera,
                                               const std::vector<std::string>& body_labels) {
  const auto [w, h] = SizeOf(camera);
  return Segment(d, -1, &camera, w, h, body_labels);
}

SegmentationImage Renderer::Segment(const mjData* d, int camera_id, const RenderCamera* pose,
                                    int w, int h, const std::vector<std::string>& body_object_names) {
  if (static_cast<int>(body_object_names.size()) != model_->nbody) {
    throw std::invalid_argument("RenderSegmentation: " + std::to_string(body_object_names.size()) +
                                " body object names for a model with " +
                                std::to_string(model_->nbody) + " bodies");
  }
  SegmentationImage seg;
  seg.width = w;
  seg.height = h;
  // Labels in body order, each object once.
  std::vector<int> body_label(model_->nbody, -1);
  std::unordered_map<std::string, int> label_of_name;
  for (int b = 0; b < model_->nbody; ++b) {
    const std::string& name = body_object_names[b];
    if (name.empty()) continue;
    auto [it, inserted] = label_of_name.emplace(name, static_cast<int>(seg.objects.size()));
    if (inserted) seg.objects.push_back({name, 0});
    body_label[b] = it->second;
  }
  {
    CurrentContext current(display_, context_);
    Draw(d, camera_id, pose, true, w, h);
    mjr_readPixels(rgb_buffer_.data(), nullptr, mjrRect{0, 0, w, h}, &con_);
    scene_.flags[mjRND_SEGMENT] = 0;
    scene_.flags[mjRND_IDCOLOR] = 0;
  }
  // With IDCOLOR each scene geom is drawn in the colour segid + 1 (0 is the background).
  std::vector<int> segid_label(scene_.ngeom, -1);
  for (int i = 0; i < scene_.ngeom; ++i) {
    const mjvGeom& g = scene_.geoms[i];
    if (g.segid < 0 || g.segid >= scene_.ngeom) continue;
    int body = -1;
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < model_->ngeom) {
      body = model_->geom_bodyid[g.objid];
    } else if (g.objtype == mjOBJ_SITE && g.objid >= 0 && g.objid < model_->nsite) {
      body = model_->site_bodyid[g.objid];
    }
    if (body >= 0) segid_label[g.segid] = body_label[body];
  }
  const size_t row = static_cast<size_t>(w);
  seg.object.assign(row * h, -1);
  for (int y = 0; y < h; ++y) {
    const uint8_t* src = &rgb_buffer_[(h - 1 - y) * row * 3];
    int* dst = &seg.object[y * row];
    for (size_t x = 0; x < row; ++x) {
      const int id = src[3 * x] | (src[3 * x + 1] << 8) | (src[3 * x + 2] << 16);
      const int segid = id - 1;
      if (segid < 0 || segid >= static_cast<int>(segid_label.size())) continue;
      const int label = segid_label[segid];
      dst[x] = label;
      if (label >= 0) ++seg.objects[label].pixels;
    }
  }
  return seg;
}

}  // namespace replan
