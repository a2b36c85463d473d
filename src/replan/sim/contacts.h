// The contacts of one body, for grasp checks, squeeze forces and what an object stands on.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace replan {

// One contact between a body's geoms and another body's, seen from the body.
struct BodyContact {
  int other_geom = -1;      // the other body's geom
  double normal_force = 0;  // N, pushing the two apart (needs the constraint forces of mj_forward)
  double normal_z = 0;      // world z of the contact normal, pointing into the body
};

// Every contact in `d` between a geom of `body` and a geom of another body.
std::vector<BodyContact> ContactsOf(const mjModel* m, const mjData* d, int body);

}  // namespace replan
