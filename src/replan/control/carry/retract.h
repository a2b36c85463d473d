// The retract after a program: the arm to a camera-clear pose, keeping what the program
// achieved (its primary term, held with a weight) and without sweeping it back on the way.
//
// The legs: the fingers open where the hand is, it backs off along its approach axis as the
// program held it (out from under what is low above it), rises above everything nearby when the
// space over the hand is free, crosses at that height and comes down onto the pose, pointing
// down; last, the joints go straight to the pose's posture nearest home.
#pragma once

#include <array>

#include "replan/control/cost.h"
#include "replan/control/motion_progress.h"
#include "replan/control/plan_driver.h"
#include "replan/sim/servo.h"
#include "replan/sim/world.h"

namespace replan {

struct RetractSettings {
  bool enabled = true;          // retract after every program
  int rollouts = 0;             // rollouts per planning iteration while retracting (0: as the
                                // program's; at most as many)
  int steps = 120;              // control steps of the retract motion's last leg
  int waypoint_steps = 50;      // control steps at most for each earlier leg
  int joint_steps = 150;        // control steps at most for the joint-space leg after it
  double joint_below_m = 0.05;  // m: ... which runs unless the palm ended this far below the
                                // pose (still inside what it reached into)
  double back_off_m = 0.12;     // m: first leg, back along the gripper's approach axis
  // m: ... and, for an approach axis nearer horizontal than vertical, on along it (up to this
  // far in all) while a scene geom stands less than out_headroom_m above the hand: a hand held
  // from the side inside a low container comes out of it before it turns to point down.
  double back_off_max_m = 0.4;
  double out_headroom_m = 0.3;
  double clear_height_m = 0.9;  // m: second leg rises to this height when the space above the
                                // hand is free of scene geoms (a ray cast)
  std::array<double, 3> position = {0.25, 0.0, 0.72};  // m: palm target when retracting
  double weight = 1.0;          // weight of the retract pose term
  double hold_weight = 5.0;     // weight of the last primary term while retracting, so what was
                                // achieved is kept
  // How much of a held primary about the scene (its unweighted cost: rad, m) a leg the servo
  // tracks may undo before the rest of the leg is planned (the joint leg: before it ends).
  double hold_tolerance = 0.02;
};

// Runs the retract on `world` through `driver` (`physics_steps` World steps a control step)
// after a program whose cost was `program_cost` and whose hand was last held as `program_hand`
// (it keeps that orientation until it has backed off). Progress reports have `retracting` set.
// Returns early when the World diverges.
void RunRetract(World& world, PlanDriver& driver, const RetractSettings& settings,
                int physics_steps, const Cost& program_cost, const HandMode& program_hand,
                const ProgressFn& progress, const FrameFn& frame);

}  // namespace replan
