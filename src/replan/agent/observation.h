// What the roles see of the world: rendered views of named cameras with each camera's intrinsics
// and pose, metric depth and instance segmentation (objects, and the moving parts of
// articulations). No simulator state: a role that holds an Observation knows only what a camera
// with a depth sensor and an instance segmenter would tell it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "replan/sim/image.h"

namespace replan {

// A pinhole camera: pose in the world frame and vertical field of view.
struct CameraModel {
  std::string name;                  // the scene's camera name, e.g. "scene"
  int width = 0, height = 0;         // px
  double fovy_deg = 45;              // vertical field of view
  std::array<double, 3> pos{};       // optical centre in the world frame (m)
  // Camera-to-world rotation, row-major; its columns are the camera's x (right), y (up) and z
  // (backwards: the camera looks along -z) axes in the world frame.
  std::array<double, 9> rot{1, 0, 0, 0, 1, 0, 0, 0, 1};

  // Focal length in px (square pixels).
  double FocalPx() const;
  // The world point that pixel (x, y) (y = 0: top row) shows at optical-axis depth `depth_m`.
  std::array<double, 3> BackProject(double x, double y, double depth_m) const;
  // The camera's viewing direction (unit, world frame).
  std::array<double, 3> Forward() const { return {-rot[2], -rot[5], -rot[8]}; }
};

// One rendered view.
struct CameraView {
  CameraModel camera;
  RgbImage rgb;
  DepthImage depth;                  // empty (0 x 0) when not asked for
  SegmentationImage objects;         // labels: catalogue object names
  SegmentationImage parts;           // labels: articulation names, on each articulation's moving
                                     // part (a door, a lever), "" elsewhere
  std::string variant;               // how this view differs from the nominal one, "" for it
};

// CameraView::variant of the scene camera's view of the state in which the last motion ended,
// before the arm retracted (where the hand was when it stopped).
inline constexpr const char* kMotionEndVariant = "at the end of the last motion, before the retract";

// What one look at the scene returns: the nominal scene-camera view first, then any variants
// (jittered pose, other resolution, noisy depth), the wrist view and the motion-end view when
// asked.
struct Observation {
  std::vector<CameraView> views;

  bool empty() const { return views.empty(); }
  // The nominal view's colour image as PNG bytes ("" when there is no view).
  std::string Png() const;
  // The motion-end view's colour image as PNG bytes ("" when there is none).
  std::string MotionEndPng() const;
};

// What a role wants to see.
struct ObservationRequest {
  bool geometry = false;  // depth and segmentation as well as colour
  int variants = 0;       // extra perturbed views of the scene camera (camera jitter, resolution,
                          // depth noise), each drawn from a fixed seed per variant index
  bool wrist = false;     // add the wrist camera's view
  bool motion_end = false;  // add the scene camera's view of where the last motion ended
                            // (kMotionEndVariant), when a motion has run
};

// The union of two requests (each field the larger).
ObservationRequest Merge(const ObservationRequest& a, const ObservationRequest& b);

}  // namespace replan
