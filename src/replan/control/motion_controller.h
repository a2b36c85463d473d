// Runs one reward program in the World with the MPC until the primary term is satisfied or the
// attempt stops improving, then retracts the arm to a camera-clear pose.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "replan/control/carry/carry.h"
#include "replan/control/carry/carry_stages.h"
#include "replan/control/carry/retract.h"
#include "replan/control/cost.h"
#include "replan/control/motion_progress.h"
#include "replan/control/plan_driver.h"
#include "replan/control/planner.h"
#include "replan/control/predictive_sampling.h"
#include "replan/control/reward_program.h"
#include "replan/control/stop_rule.h"
#include "replan/sim/world.h"

namespace replan {

struct MotionSettings {
  SamplingSettings sampling;           // the MPC
  int physics_steps_per_control = 5;   // World physics steps per control step (3 ms each)
  int plan_every = 1;                  // lock-step: control steps per planning iteration (the
                                       // World acts on the last policy in between)
  int warmup_steps = 20;               // control steps before success may be declared
  double success_cost = 0.02;          // primary term's cost at or under this is success
  StopRule stop;                       // when an attempt stops for lack of progress
  int max_steps_per_attempt = 1500;    // hard cap on control steps per attempt
  int max_attempts = 2;                // attempts, each from the state the previous left
  bool carry_shaping = true;           // stage programs that carry an object (reach, grasp, carry)
  CarryStageSettings carry;            // when the gripper closes, how hard, the lift's weight
  CarryShapingSettings shaping;        // the carry's shaping terms and the open hand's descent
                                       // onto a box (CarryPlan, CarryPlan::grasp)
  // Plan on a thread of its own while the World advances at the wall clock's rate (PlanDriver);
  // off: lock-step, the same result per seed on any machine (benchmarks).
  bool realtime = false;
  RetractSettings retract;             // the retract to a camera-clear pose afterwards
  // A program that stalled or ran out of steps succeeds when its primary term, about the scene
  // alone, is within success_cost once the retract is over (MotionResult::met_by_retract).
  bool success_after_retract = true;
};

// kTimeout: the last attempt used all its control steps; kStalled: it stopped early because the
// primary term had stopped improving (MotionSettings::stop).
enum class MotionReason { kConverged, kTimeout, kStalled, kDiverged, kInvalidProgram };
const char* MotionReasonName(MotionReason reason);

struct TermReport {
  std::string label;
  bool primary = false;
  double start_cost = 0;
  double end_cost = 0;             // when the program ended (before the retract)
  double after_retract_cost = 0;   // once the retract is over (end_cost when none ran)
};

// One point of a motion's cost curve: simulated time since the motion began, the primary term's
// unweighted cost and the weighted total.
struct CostSample {
  double t = 0;
  double primary = 0;
  double total = 0;
};
// Keeps at most `max_points` of `curve`, evenly spread, first and last always kept.
std::vector<CostSample> ThinCurve(const std::vector<CostSample>& curve, size_t max_points);

struct MotionResult {
  bool success = false;
  MotionReason reason = MotionReason::kTimeout;
  std::string detail;            // e.g. the divergence message or the program's errors
  int attempts = 0;
  bool retracted = false;        // the retract ran after the program
  // A success whose primary term was still within success_cost once the retract was over; false
  // when the retract undid it (swept an opened door back, knocked a placed object off). A
  // primary about where the robot's hand is (a reach) counts as held: the retract leaves it.
  bool held_after_retract = false;
  // A success reached only during the retract: the program stalled or ran out of steps, and its
  // primary term about the scene was met once the arm had withdrawn (a door let go of short of
  // open, pushed the rest of the way by the opening hand while the retract held the term).
  bool met_by_retract = false;
  int control_steps = 0;         // control steps of the program (without the retract)
  double sim_time_s = 0;         // simulated time of the program (without the retract)
  double total_sim_time_s = 0;   // simulated time of everything, retract included
  double wall_time_s = 0;        // wall time of everything, retract included
  std::vector<TermReport> terms;
  std::vector<std::string> touched;  // catalogue objects the robot touched
  double max_speed_ratio = 0;    // peak |joint speed| / limit over the run
  SamplingStats planner;         // what the planner did (rollouts, their physics steps, ...)
  std::vector<CostSample> cost_curve;  // every attempt's control steps, thinned to a few hundred
  std::vector<CostSample> step_costs;  // every control step of every attempt, not thinned
  std::vector<int> attempt_steps;      // control steps of each attempt, in order
  bool realtime = false;         // run with MotionSettings::realtime
  RealtimeStats realtime_stats;  // ... and how far its planning lagged (retract included)

  // The program's primary term's report, or null (an invalid program has no terms).
  const TermReport* primary_term() const {
    for (const TermReport& t : terms) {
      if (t.primary) return &t;
    }
    return nullptr;
  }
  // A success the retract undid (held_after_retract is true for every success it left alone).
  bool undone_by_retract() const { return success && !held_after_retract; }
};


// Drives one World: its planner is made once, for the World's scene model and servo, and reset
// for every program.
class MotionController {
 public:
  // `world` must outlive the controller.
  explicit MotionController(World& world, MotionSettings settings = {});

  // Runs `program` from the World's current state.
  MotionResult Run(const RewardProgram& program, const ProgressFn& progress = {},
                   const FrameFn& frame = {});
  // Parses and validates `text` against the World's scene first; an invalid program is a result
  // with reason kInvalidProgram and the errors in `detail`.
  MotionResult Run(const std::string& text, const ProgressFn& progress = {},
                   const FrameFn& frame = {});

  const MotionSettings& settings() const { return settings_; }
  World& world() { return world_; }

 private:
  World& world_;
  MotionSettings settings_;
  std::unique_ptr<Planner> planner_;
};

}  // namespace replan
