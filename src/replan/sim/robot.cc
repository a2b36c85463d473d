#include "replan/sim/robot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "replan/common/error.h"
#include "replan/sim/frames.h"

namespace replan {
namespace {

// Id of a named element, or an InputError naming the element, its kind and the file.
int RequireId(const mjModel* m, mjtObj type, const std::string& name, const char* kind,
              const std::string& file) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw InputError(fmt::format("{}: robot: {} '{}' not found", file, kind, name));
  }
  return id;
}

// The 7 values of a custom numeric field.
std::array<double, kArmDof> RequireNumeric(const mjModel* m, const std::string& name,
                                           const std::string& file) {
  int id = RequireId(m, mjOBJ_NUMERIC, name, "custom numeric", file);
  if (m->numeric_size[id] != kArmDof) {
    throw InputError(fmt::format("{}: robot: custom numeric '{}' has {} values; expected {}", file,
                                 name, m->numeric_size[id], kArmDof));
  }
  std::array<double, kArmDof> out{};
  std::copy_n(m->numeric_data + m->numeric_adr[id], kArmDof, out.begin());
  return out;
}

}  // namespace

Robot Robot::FromModel(const mjModel* m, const std::string& file) {
  Robot r;
  for (int i = 0; i < kArmDof; ++i) {
    const std::string joint = fmt::format("joint{}", i + 1);
    int j = RequireId(m, mjOBJ_JOINT, joint, "joint", file);
    if (m->jnt_type[j] != mjJNT_HINGE) {
      throw InputError(fmt::format("{}: robot: joint '{}' must be a hinge", file, joint));
    }
    if (!m->jnt_limited[j]) {
      throw InputError(fmt::format("{}: robot: joint '{}' has no range", file, joint));
    }
    r.joint_id[i] = j;
    r.qpos_adr[i] = m->jnt_qposadr[j];
    r.dof_adr[i] = m->jnt_dofadr[j];
    r.q_min[i] = m->jnt_range[2 * j];
    r.q_max[i] = m->jnt_range[2 * j + 1];

    const std::string actuator = fmt::format("actuator{}", i + 1);
    int a = RequireId(m, mjOBJ_ACTUATOR, actuator, "actuator", file);
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) {
      throw InputError(
          fmt::format("{}: robot: actuator '{}' must drive joint '{}'", file, actuator, joint));
    }
    if (!m->actuator_forcelimited[a]) {
      throw InputError(fmt::format("{}: robot: actuator '{}' has no forcerange", file, actuator));
    }
    r.actuator_id[i] = a;
    r.torque_max[i] = std::max(std::abs(m->actuator_forcerange[2 * a]),
                               std::abs(m->actuator_forcerange[2 * a + 1]));
  }
  r.speed_max = RequireNumeric(m, "panda_speed_limit", file);
  r.home = RequireNumeric(m, "panda_home", file);

  for (int k = 0; k < 2; ++k) {
    const std::string finger = fmt::format("finger_joint{}", k + 1);
    int j = RequireId(m, mjOBJ_JOINT, finger, "joint", file);
    if (m->jnt_type[j] != mjJNT_SLIDE) {
      throw InputError(fmt::format("{}: robot: joint '{}' must be a slide", file, finger));
    }
    r.finger_joint[k] = j;
    r.finger_qpos_adr[k] = m->jnt_qposadr[j];
  }
  if (!m->jnt_limited[r.finger_joint[0]]) {
    throw InputError(fmt::format("{}: robot: joint 'finger_joint1' has no range", file));
  }
  r.finger_open_m = m->jnt_range[2 * r.finger_joint[0] + 1];
  r.gripper_actuator = RequireId(m, mjOBJ_ACTUATOR, "gripper", "actuator", file);
  if (m->actuator_ctrllimited[r.gripper_actuator]) {
    r.grip_setpoint_m = std::min(0.0, m->actuator_ctrlrange[2 * r.gripper_actuator]);
  }
  r.palm_site = RequireId(m, mjOBJ_SITE, "palm", "site", file);
  r.hand_body = RequireId(m, mjOBJ_BODY, "hand", "body", file);
  r.base_body = RequireId(m, mjOBJ_BODY, "link0", "body", file);

  // Bodies are numbered depth first, so a parent always precedes its descendants.
  r.first_body = r.base_body;
  r.last_body = r.base_body;
  std::vector<bool> in_robot(m->nbody, false);
  in_robot[r.base_body] = true;
  for (int b = r.base_body + 1; b < m->nbody; ++b) {
    if (in_robot[m->body_parentid[b]]) {
      in_robot[b] = true;
      r.last_body = b;
    }
  }
  for (int b = r.first_body; b <= r.last_body; ++b) {
    if (!in_robot[b]) {
      const char* name = mj_id2name(m, mjOBJ_BODY, b);
      throw InputError(
          fmt::format("{}: robot: body '{}' lies inside the robot's body range but is "
                      "not part of the robot; declare the robot contiguously",
                      file, name ? name : "?"));
    }
  }
  if (!r.OwnsBody(r.hand_body)) {
    throw InputError(fmt::format("{}: robot: body 'hand' is not a descendant of 'link0'", file));
  }
  // The palm's yaw in the home posture: the hand turns back to it when the arm retracts.
  mjData* d = mj_makeData(m);
  for (int j = 0; j < kArmDof; ++j) d->qpos[r.qpos_adr[j]] = r.home[j];
  mj_kinematics(m, d);
  r.home_palm_yaw_rad = FloorYaw(d->site_xmat + 9 * r.palm_site);
  mj_deleteData(d);
  return r;
}

}  // namespace replan
