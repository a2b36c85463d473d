#include "replan/sim/reach_check.h"

#include <algorithm>

namespace replan {

namespace {

// Whether `body` is `ancestor` or hangs below it.
bool Below(const mjModel* m, int body, int ancestor) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == ancestor) return true;
  }
  return ancestor == 0;
}

}  // namespace

std::vector<HandleReach> CheckHandleReach(const Scene& scene, const ArmController& arm,
                                          int samples) {
  samples = std::max(samples, 2);
  const mjModel* m = scene.model();
  std::vector<HandleReach> out;
  mjData* d = mj_makeData(m);
  for (const SceneObject& object : scene.objects()) {
    for (const Part& part : object.parts) {
      if (!part.grasp_frame) continue;
      for (const Articulation& a : object.articulations) {
        if (!Below(m, m->site_bodyid[part.site_id], m->jnt_bodyid[a.joint_id])) continue;
        HandleReach reach;
        reach.part = part.name;
        reach.articulation = a.name;
        reach.closed = a.closed;
        reach.open = a.open;
        bool held_so_far = true;
        for (int i = 0; i < samples; ++i) {
          HandleReachSample sample;
          sample.fraction = static_cast<double>(i) / (samples - 1);
          sample.joint_value = a.closed + sample.fraction * (a.open - a.closed);
          mj_resetData(m, d);
          d->qpos[a.qpos_adr] = sample.joint_value;
          sample.reach = arm.FramePostureAt(m, d, part.site_id);
          held_so_far = held_so_far && sample.reach.reached;
          if (held_so_far) reach.held_to_fraction = sample.fraction;
          reach.samples.push_back(std::move(sample));
        }
        out.push_back(std::move(reach));
      }
    }
  }
  mj_deleteData(d);
  return out;
}

}  // namespace replan
