// What the motion controller asks of a planner. A planner is made once for a model and a servo
// and allocates everything it needs then; each program resets it, and the controller then asks
// for one optimisation iteration at a time and for the action its policy takes at a time.
#pragma once

#include <mujoco/mujoco.h>

#include "replan/control/cost.h"
#include "replan/control/spline.h"
#include "replan/sim/servo.h"

namespace replan {

// What a planner did since its last Reset.
struct SamplingStats {
  long iterations = 0;
  long rollout_steps = 0;    // physics steps taken inside rollouts
  double rollout_seconds = 0;  // wall time spent in rollouts
  int diverged_rollouts = 0;
  long rollouts = 0;         // rollouts started
  long pruned_rollouts = 0;  // rollouts abandoned as dearer than a finished one
  long solver_iterations = 0;  // constraint-solver iterations over the rollouts' physics steps
  long contacts = 0;           // contacts over the rollouts' physics steps
  long frozen_objects = 0;     // over iterations: resting objects frozen in its rollouts
  long thawed_objects = 0;     // over rollouts: frozen objects a moving body came near
};

class Planner {
 public:
  virtual ~Planner() = default;

  // Starts a program: forgets the last program's policy, statistics and rollout count, so a
  // program planned by a planner that ran others before gives the same result as by a new one.
  // The policy holds `action` from `time`.
  virtual void Reset(const Action& action, double time) = 0;
  // What is minimised from the next iteration on (kept by pointer; it must outlive its use).
  virtual void SetCost(const Cost* cost) = 0;
  // Nominal policy = hold `action` from `time`.
  virtual void ResetPolicy(const Action& action, double time) = 0;
  // Rollouts per iteration from now on (1 up to the number the planner was made for).
  virtual void SetRolloutCount(int count) = 0;
  // One planning iteration from `state`; returns the best plan's cost.
  virtual double Optimize(const mjData* state) = 0;
  // The policy's action at `time`.
  virtual Action ActionAt(double time) const = 0;
  // The policy (a copy of it can act while the planner goes on: real time).
  virtual const SplinePolicy& policy() const = 0;
  // The planner's own copy of the servo (configured like the World's, e.g. the hand mode).
  virtual Servo& servo() = 0;
  // The planning model (the scene's model with the planner's own options).
  virtual const mjModel* model() const = 0;
  virtual const SamplingStats& stats() const = 0;
};

}  // namespace replan
