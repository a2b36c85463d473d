// Small facts about MuJoCo frames (row-major 3x3 rotation matrices, as in xmat and site_xmat).
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>

namespace replan {

// The heading about world z of a frame's x axis projected on the floor (rad, -pi..pi).
inline double FloorYaw(const mjtNum* mat) { return std::atan2(mat[3], mat[0]); }

// The yaw of the top-down hand frame (x = (cos yaw, sin yaw, 0), y = (sin yaw, -cos yaw, 0),
// z = down) nearest to the frame `mat`, i.e. with the smallest rotation between them: where a
// hand held some other way (its approach axis level, into a door's handle) turns to point down
// with the least sweep of its fingers. The rotation's trace, x.xd + y.yd + z.zd, is
// cos(yaw) (x_x - y_y) + sin(yaw) (x_y + y_x) - z_z, largest at this yaw. The gripper is
// symmetric under a half turn about its approach axis, so yaw and yaw + pi hold the same.
inline double NearestTopDownYaw(const mjtNum* mat) {
  return std::atan2(mat[3] + mat[1], mat[0] - mat[4]);
}

// How far a horizontal offset (dx, dy) reaches along the frame's x and y axes, unsigned (m).
struct AxesOffset {
  double x, y;
};
inline AxesOffset HorizontalOffsetAlongAxes(const mjtNum* mat, double dx, double dy) {
  return {std::abs(dx * mat[0] + dy * mat[3]), std::abs(dx * mat[1] + dy * mat[4])};
}

}  // namespace replan
