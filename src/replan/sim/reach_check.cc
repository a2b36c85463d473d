#include "replan/sim/reach_check.h"

#include <algorithm>
#include <cmath>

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

std::vector<EntryReach> CheckEntryReach(const Scene& scene, const ArmController& arm,
                                        double side_headroom_m,
                                        const std::vector<double>& side_pitches_rad) {
  const mjModel* m = scene.model();
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  std::vector<EntryReach> out;
  for (const SceneObject& object : scene.objects()) {
    for (const Part& part : object.parts) {
      if (!part.has_enter()) continue;
      EntryReach entry;
      entry.part = part.name;
      const mjtNum* rot = d->site_xmat + 9 * part.site_id;
      const auto& e = part.enter_axis;
      const double ex = rot[0] * e[0] + rot[1] * e[1] + rot[2] * e[2];
      const double ey = rot[3] * e[0] + rot[4] * e[1] + rot[5] * e[2];
      const mjtNum* s = d->site_xpos + 3 * part.site_id;
      const std::array<double, 3> position = {s[0], s[1], s[2]};
      // A way in more horizontal than vertical, under a low top, is taken from the side.
      const mjtNum up[3] = {0, 0, 1};
      int geom = -1;
      const mjtNum room = mj_ray(m, d, s, up, kSceneGeomGroups, 1, -1, &geom);
      entry.from_side = std::hypot(ex, ey) >= 0.5 && room >= 0 && room < side_headroom_m;
      if (entry.from_side) {
        entry.yaw_rad = std::atan2(ey, ex);
        for (double pitch : side_pitches_rad) {
          const FrameReach r = arm.SidePostureAt(m, d, position, entry.yaw_rad, pitch);
          const bool first = pitch == side_pitches_rad.front();
          if (first || r.position_error_m < entry.reach.position_error_m) {
            entry.reach = r;
            entry.pitch_rad = pitch;
          }
          if (r.reached) break;
        }
      } else {
        const mjtNum* body = d->xmat + 9 * object.body_id;
        entry.yaw_rad = std::atan2(body[3], body[0]);
        entry.reach = arm.TopDownPostureAt(m, position, entry.yaw_rad);
      }
      out.push_back(std::move(entry));
    }
  }
  mj_deleteData(d);
  return out;
}

}  // namespace replan
