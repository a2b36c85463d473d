// The box that bounds an object's geoms, for object sizes in prompts and rewards.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace replan {

// An axis-aligned box in the frame of a body: its centre offset and half sizes (m).
struct LocalBox {
  std::array<double, 3> centre{};
  std::array<double, 3> half{};
};

// The box, in the frame of body `root` at the pose in `d` (needs mj_kinematics), that bounds
// every geom of `bodies`; planes are skipped. Zeros when there is no geom.
LocalBox BoundingBox(const mjModel* m, const mjData* d, int root, const std::vector<int>& bodies);

// BoundingBox's half sizes.
std::array<double, 3> BoundingHalfExtents(const mjModel* m, const mjData* d, int root,
                                          const std::vector<int>& bodies);

}  // namespace replan
