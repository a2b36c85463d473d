#include "replan/agent/observation.h"

#include <algorithm>
#include <cmath>

namespace replan {

double CameraModel::FocalPx() const {
  return 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
}

std::array<double, 3> CameraModel::BackProject(double x, double y, double depth_m) const {
  const double f = FocalPx();
  // Camera frame: x right, y up, looking along -z; pixel centres at +0.5.
  const double cx = (x + 0.5 - 0.5 * width) / f * depth_m;
  const double cy = -(y + 0.5 - 0.5 * height) / f * depth_m;
  const double cz = -depth_m;
  return {pos[0] + rot[0] * cx + rot[1] * cy + rot[2] * cz,
          pos[1] + rot[3] * cx + rot[4] * cy + rot[5] * cz,
          pos[2] + rot[6] * cx + rot[7] * cy + rot[8] * cz};
}

std::string Observation::Png() const {
  if (views.empty() || views.front().rgb.width == 0) return "";
  std::vector<uint8_t> png = EncodePng(views.front().rgb);
  return std::string(png.begin(), png.end());
}

std::string Observation::MotionEndPng() const {
  for (const auto& view : views) {
    if (view.variant == kMotionEndVariant && view.rgb.width > 0) {
      std::vector<uint8_t> png = EncodePng(view.rgb);
      return std::string(png.begin(), png.end());
    }
  }
  return "";
}

ObservationRequest Merge(const ObservationRequest& a, const ObservationRequest& b) {
  return {a.geometry || b.geometry, std::max(a.variants, b.variants), a.wrist || b.wrist,
          a.motion_end || b.motion_end};
}

}  // namespace replan
