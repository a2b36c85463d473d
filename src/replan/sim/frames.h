// Small facts about MuJoCo frames (row-major 3x3 rotation matrices, as in xmat and site_xmat).
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>

namespace replan {

// The heading about world z of a frame's x axis projected on the floor (rad, -pi..pi).
inline double FloorYaw(const mjtNum* mat) { return std::atan2(mat[3], mat[0]); }

// How far a horizontal offset (dx, dy) reaches along the frame's x and y axes, unsigned (m).
struct AxesOffset {
  double x, y;
};
inline AxesOffset HorizontalOffsetAlongAxes(const mjtNum* mat, double dx, double dy) {
  return {std::abs(dx * mat[0] + dy * mat[3]), std::abs(dx * mat[1] + dy * mat[4])};
}

}  // namespace replan
