// The box that bounds an object's geoms, for object sizes in prompts and rewards.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace replan {

// Half sizes (m) of the axis-aligned box, in the frame of body `root` at the pose in `d` (needs
// mj_kinematics), that bounds every geom of `bodies`; planes are skipped. Zeros when no geom.
std::array<double, 3> BoundingHalfExtents(const mjModel* m, const mjData* d, int root,
                                          const std::vector<int>& bodies);

}  // namespace replan
