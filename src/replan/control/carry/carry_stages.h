// The stages of a program that carries an object, and the hand mode of every control step.
//
// A carry found in the program's cost (CarryPlan) runs in stages judged from the
// World's state once per control step: reach the object with the gripper open, close it once the
// palm is at the object, and carry it (the program's own terms and the carry's shaping terms)
// while both fingers hold it. The stage fixes the gripper's command instead of leaving it to the
// sampler: a sampled opening costs nothing until the fingers move, so the hand can arrive with
// them partly open, and an object wedged between the fingertips is lifted by its top edges and
// falls. Without a carry the hand keeps the program's mode throughout.
#pragma once

#include "replan/control/carry/carry.h"
#include "replan/control/cost.h"
#include "replan/sim/scene.h"
#include "replan/sim/servo.h"
#include "replan/sim/world.h"

namespace replan {

struct CarryStageSettings {
  double grasp_distance_m = kGraspDistance;  // m: the gripper closes once the palm is this close
  double grip_squeeze_m = 0.015;  // m: a box grasped by its body is gripped to its width less this
  double lift_weight = 5;         // weight of the lift term of an object taken away
  // Weight of the entry gate of an object held from the side (CarryShapingSettings::
  // entry_lined_up_m): above 1, going past the gate off the way in costs more than the distance
  // it gains towards the target.
  double entry_gate_weight = 1;
};

class CarryStages {
 public:
  // `cost` holds the program's terms and the shaping terms of its carry `carry` (CarryPlan) and
  // is re-weighted by Update; `program_hand` is how the program holds the hand
  // (CarryPlan::grasp). `cost` must outlive this.
  CarryStages(Cost& cost, const Carry& carry, const Scene& scene,
              const CarryStageSettings& settings, const HandMode& program_hand);

  // From the World's state after a control step (before the next): re-weights the cost's
  // terms for the stage and sets the hand mode of the next step. True when the hand mode changed.
  bool Update(const World& world);
  // The hand mode now (the program's until the first Update).
  const HandMode& hand() const { return hand_; }

 private:
  // The gripper opening the stage fixes (0 closed .. 1 open), or -1 when there is no carry.
  double UpdateStage(const World& world);

  Cost& cost_;
  Carry carry_;
  CarryStageSettings settings_;
  bool active_;
  bool closing_ = false;
  bool holding_ = false;
  bool close_on_touch_ = false;
  double grip_ = 0;  // the opening commanded while closing
  std::vector<double> base_weights_;
  HandMode hand_;
  // The program's floor and stand-off: for the open hand on its way to the object only.
  int reach_body_ = -1;
  double standoff_m_ = 0;
};

}  // namespace replan
