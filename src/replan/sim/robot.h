// The arm as the controller sees it: ids, addresses and limits resolved from the MJCF by name.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>

namespace replan {

inline constexpr int kArmDof = 7;

// mj_ray's geom-group filter that sees the scene but not the robot: the robot's geoms are in
// group 1 (robot/panda.xml's default class).
inline constexpr mjtByte kSceneGeomGroups[mjNGROUP] = {1, 0, 1, 1, 1, 1};

struct Robot {
  std::array<int, kArmDof> joint_id{};      // joint1..joint7
  std::array<int, kArmDof> qpos_adr{};
  std::array<int, kArmDof> dof_adr{};
  std::array<int, kArmDof> actuator_id{};   // torque motors actuator1..actuator7
  std::array<double, kArmDof> q_min{}, q_max{};        // joint range (rad)
  std::array<double, kArmDof> torque_max{};           // actuator force range (N m)
  std::array<double, kArmDof> speed_max{};            // rad/s, from <custom> panda_speed_limit
  std::array<double, kArmDof> home{};                 // rad, from <custom> panda_home
  double home_palm_yaw_rad = 0;              // the palm's yaw (FloorYaw) in the home posture
  int finger_joint[2] = {-1, -1};            // finger_joint1, finger_joint2
  int finger_qpos_adr[2] = {-1, -1};
  int gripper_actuator = -1;                 // position servo on the fingers
  double finger_open_m = 0.04;               // finger joint range upper bound (m)
  // The servo's setpoint when the hand is shut (opening 0): its ctrlrange's lower bound. Below
  // the closed position it squeezes whatever is between the fingers at the servo's force limit,
  // as a real gripper's grasp(force) does, instead of at kp times what it is short of closed.
  double grip_setpoint_m = 0;
  int palm_site = -1;                        // "palm": between the finger pads
  int hand_body = -1;                        // "hand"
  int base_body = -1;                        // "link0"
  int first_body = -1, last_body = -1;       // robot bodies are the id range [first, last]

  // Resolves every id from `m`; throws InputError naming the missing element.
  static Robot FromModel(const mjModel* m, const std::string& file);
  bool OwnsBody(int body_id) const { return body_id >= first_body && body_id <= last_body; }
};

}  // namespace replan
