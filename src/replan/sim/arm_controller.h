// The arm's joint-space servo that tracks an end-effector target inside every physics step.
//
// The MPC's action is a palm target (position, yaw about the approach axis) and a gripper
// opening. Between mj_step1 and mj_step2 the controller turns it into joint torques: pose error
// -> desired palm twist -> damped least squares on the palm Jacobian + a null-space posture term
// -> joint velocities scaled to the arm's speed limits -> velocity servo with gravity
// compensation (qfrc_bias), clamped to the torque limits. The same code runs in the World and in
// every MPC rollout, so the planner predicts what the servo will do.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <vector>

#include "replan/sim/robot.h"
#include "replan/sim/servo.h"

namespace replan {

struct ArmControllerSettings {
  double position_gain = 6.0;           // 1/s: palm speed per metre of position error
  double position_error_clip_m = 0.10;  // m: position error is clipped to this length
  double max_linear_speed_m_s = 0.6;    // m/s: palm speed limit
  double orientation_gain = 5.0;        // 1/s: angular speed per radian of orientation error
  double max_angular_speed_rad_s = 2.0;  // rad/s: palm turn rate limit
  double damping = 0.05;                // damped-least-squares lambda
  double posture_gain = 1.5;            // 1/s: null-space pull towards the home posture
  double joint_target_gain = 6.0;       // 1/s: joint speed per radian short of a joint target
  double joint_limit_margin_rad = 0.05;  // commanded motion into a limit stops this close to it
  double wrist_turn_margin_rad = 0.15;   // when the wrist cannot turn to the nearer of two
                                         // half-turn-equivalent frames, it turns to the other one
                                         // if that ends at least this far inside the wrist's range
  double speed_fraction = 0.8;          // joint speed commands stay under this share of the limit
                                        // (contacts can push a joint past its command)
  std::array<double, kArmDof> velocity_gain = {60, 60, 60, 60, 12, 12, 5};  // N m s/rad
};

// Scratch memory for one thread; sized once for the model, reused every step.
struct ArmControllerWorkspace {
  explicit ArmControllerWorkspace(const mjModel* m);
  std::vector<mjtNum> jacp, jacr;  // 3 x nv each
};

// How near the arm comes to holding the hand in a frame (FramePostureAt, SidePostureAt,
// TopDownPostureAt).
struct FrameReach {
  bool reached = false;         // within 5 mm and 0.05 rad of the frame
  double position_error_m = 0;  // the palm's distance from the target at the end of the solve
  double turn_error_rad = 0;    // the palm's turn from the frame, either way round
  std::vector<double> joints;   // the posture, when reached
};

class ArmController : public Servo {
 public:
  ArmController(const mjModel* m, const Robot& robot, ArmControllerSettings settings = {});

  std::unique_ptr<Servo> Clone() const override;
  void Reserve(const mjModel* m, int workers) override;
  void Apply(const mjModel* m, mjData* d, const Action& action, int worker) override;
  Action CurrentAction(const mjData* d) const override;
  const Action& lower() const override { return ActionLower(); }
  const Action& upper() const override { return ActionUpper(); }
  // The yaw is fixed by the grasp while it follows a part's frame or a body's faces, keeps a
  // fixed yaw or approaches from the side; the gripper while the grasp fixes its opening.
  bool active(int i) const override {
    if (i == 3) {
      return grasp_.frame_site < 0 && grasp_.align_body < 0 && !grasp_.has_fixed_yaw &&
             !grasp_.has_side_approach;
    }
    if (i == 4) return grasp_.gripper < 0;
    return true;
  }
  // Throws InputError when a joint target does not have one position per arm joint.
  void SetGrasp(const HandMode& grasp) override;
  HandMode grasp() const override { return grasp_; }

  // The yaw a top-down hand turns to under the current grasp at the state `d`: the fixed yaw,
  // the aligned body's face nearest to the preferred or the palm's yaw, or else `action_yaw_rad`.
  double TopDownYaw(const mjData* d, double action_yaw_rad) const;

  // The arm's joint positions with the palm at `position` pointing down at `yaw_rad`, nearest
  // the home posture: damped least squares from home on the kinematics alone (no contacts).
  // Empty when the pose is out of reach (the residual stays above 5 mm or 0.05 rad).
  std::vector<double> PostureAt(const mjModel* m, const std::array<double, 3>& position,
                                double yaw_rad) const;
  // The same solve with how near it came: the palm's distance from `position` and the larger
  // of its tilt from pointing down and its turn from `yaw_rad` (either way round).
  FrameReach TopDownPostureAt(const mjModel* m, const std::array<double, 3>& position,
                              double yaw_rad) const;

  // Whether the arm can hold the palm at `site` in the site's frame (a handle's grasp frame) with
  // the rest of the scene as in `state`: the same damped least squares from home, on the
  // kinematics alone (contacts are not considered). `state` is left as it is.
  FrameReach FramePostureAt(const mjModel* m, const mjData* state, int site) const;

  // Whether the arm can hold the palm at `position` from the side: the approach axis along the
  // horizontal direction `yaw_rad`, tilted down by `pitch_rad`, the fingers closing horizontally
  // across it (HandMode::has_side_approach). The same solve as FramePostureAt.
  FrameReach SidePostureAt(const mjModel* m, const mjData* state,
                           const std::array<double, 3>& position, double yaw_rad,
                           double pitch_rad) const;

  // Writes arm torques and the gripper command into d->ctrl. Needs mj_step1-level data.
  void Compute(const mjModel* m, mjData* d, const Action& action, ArmControllerWorkspace& ws) const;


  // Lower and upper bounds of each action dimension (the MPC samples inside them).
  static const Action& ActionLower();
  static const Action& ActionUpper();

  const Robot& robot() const { return robot_; }
  const ArmControllerSettings& settings() const { return settings_; }

 private:
  // Joint velocities that send the palm to the action's target (damped least squares and the
  // null-space posture term), before limits and scaling.
  void PalmVelocity(const mjModel* m, mjData* d, const Action& action, ArmControllerWorkspace& ws,
                    mjtNum qd[kArmDof]) const;
  // Moves the arm's joints of `d` from home towards the palm target under this grasp: joint
  // velocities integrated on the kinematics for a fixed number of iterations, within the joint
  // limits; `d` ends at mj_kinematics level.
  // Called on a copy made for the solve: it turns its own posture term off near the end.
  void SolvePosture(const mjModel* m, mjData* d, const Action& target);
  // SolvePosture for the palm at `position` under `grasp` on a copy of `state` (a fresh state
  // when null): how near it came, the turn from the wanted frame measured by `turn_of` on the
  // solved state.
  FrameReach ReachUnder(const mjModel* m, const mjData* state, const HandMode& grasp,
                        const std::array<double, 3>& position, double yaw_rad,
                        const std::function<double(const mjData*)>& turn_of) const;
  // Picks (xd, yd) or its half turn as the target frame for a palm with x axis x; see the .cc.
  void ChooseHalfTurn(const mjData* d, const mjtNum x[3], mjtNum xd[3], mjtNum yd[3]) const;

  Robot robot_;
  ArmControllerSettings settings_;
  HandMode grasp_;
  std::vector<ArmControllerWorkspace> workspaces_;
};

}  // namespace replan
