// What turns an MPC action into actuator commands inside every physics step.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <limits>
#include <memory>
#include <vector>

namespace replan {

// Action layout used by every servo: up to five numbers; the arm uses palm target x, y, z (m),
// yaw (rad) and gripper opening (0 closed .. 1 open).
inline constexpr int kActionDim = 5;
using Action = std::array<double, kActionDim>;

// How the hand is held while a program runs (part of the per-program configuration): its
// orientation, and whether the gripper follows the action or a fixed command.
struct HandMode {
  // Orient like this site's frame (its z = approach axis) instead of top-down; -1: top-down.
  int frame_site = -1;
  // From the side instead of top-down (has_side_approach): the approach axis points along the
  // horizontal direction side_yaw_rad, tilted down by side_pitch_rad, and the fingers close
  // horizontally across it. The descend_* floor below is then measured along that axis: behind
  // descend_body's origin instead of above it, off the approach line instead of off the
  // vertical through it.
  bool has_side_approach = false;
  double side_yaw_rad = 0;
  double side_pitch_rad = 0;
  // Top-down with the yaw taken from this body's horizontal x axis plus yaw_offset_rad, to the
  // nearest multiple of yaw_period_rad (the fingers close across a box's faces); -1: the action's
  // yaw.
  int align_body = -1;
  double yaw_offset_rad = 0;
  double yaw_period_rad = 3.141592653589793;
  // Of the body's face yaws, the one nearest to preferred_yaw_rad when has_preferred_yaw, else
  // the one nearest to the palm's current yaw.
  bool has_preferred_yaw = false;
  double preferred_yaw_rad = 0;
  // Top-down at fixed_yaw_rad instead of the action's or align_body's yaw: a hand holding the
  // body it aligns to keeps a fixed yaw (see CarryStages).
  bool has_fixed_yaw = false;
  double fixed_yaw_rad = 0;
  // While the palm is off this body's origin by more than descend_within_y_m along its y axis
  // (the fingers' closing axis) or descend_within_x_m along its x axis (the fingers' width), its
  // target stays at least descend_height_m above that origin: open fingers come down on a box
  // only over it, as a real grasp comes down from a pre-grasp pose. -1: no such floor.
  int descend_body = -1;
  double descend_height_m = 0, descend_within_x_m = 0, descend_within_y_m = 0;
  // The box's horizontal half sizes along the body's x and y (m): turned against the fingers,
  // it reaches further along their closing axis than square to them, and the allowance along
  // the palm's y shrinks by as much. Zero: no such allowance for the turn.
  std::array<double, 2> descend_half_m{};
  // The floor holds only while the palm is higher than this above the body's origin (m): once
  // the open fingertips are down past a box's top, beside or around it, lifting them would drag
  // it. Lowest: always.
  double descend_above_m = std::numeric_limits<double>::lowest();
  // With descend_above_m: the floor rises from there by this much per metre the palm is off
  // beyond the allowance, up to descend_height_m (a funnel: the nearer the middle, the lower
  // the hand may come, so the planner sees a palm that centres get nearer). 0: a step.
  double descend_slope = 0;
  // With frame_site: while the hand is turned from the site's frame by more than
  // frame_standoff_turn_rad[0], the palm's target stays behind the site along its approach axis
  // (its z), by all of frame_standoff_m from frame_standoff_turn_rad[1] on, so an open hand
  // squares itself to a side grasp before it reaches the part instead of arriving askew and
  // pushing it. 0: no stand-off.
  double frame_standoff_m = 0;
  std::array<double, 2> frame_standoff_turn_rad = {0.15, 0.35};
  // A fixed gripper opening, 0 (closed) .. 1 (open), instead of the action's; -1: the action's.
  double gripper = -1;
  // The arm moves its joints straight to these positions (rad; as many as the servo's arm has)
  // instead of sending the palm to the action's target: a retract that ends in one posture
  // wherever the program left the arm. Empty: the action's palm target.
  std::vector<double> joint_target;

  bool operator==(const HandMode&) const = default;
};

class Servo {
 public:
  virtual ~Servo() = default;
  // An independent copy (the planner keeps its own).
  virtual std::unique_ptr<Servo> Clone() const = 0;
  // Allocates scratch memory for `workers` threads; Apply's `worker` must be below it.
  virtual void Reserve(const mjModel* m, int workers) = 0;
  // Writes d->ctrl from `action`; called between mj_step1 and mj_step2. Threads must use
  // distinct `worker` indices.
  virtual void Apply(const mjModel* m, mjData* d, const Action& action, int worker) = 0;
  // The action that holds the current state (the planner's starting policy).
  virtual Action CurrentAction(const mjData* d) const = 0;
  // Bounds of each action dimension.
  virtual const Action& lower() const = 0;
  virtual const Action& upper() const = 0;
  // Whether dimension i is currently meaningful (the planner does not perturb the others).
  virtual bool active(int i) const { return i >= 0 && i < kActionDim; }
  // The hand's orientation mode; servos without one ignore it.
  virtual void SetGrasp(const HandMode&) {}
  virtual HandMode grasp() const { return {}; }
};

}  // namespace replan
