// How the motion controller's planner and the World take turns.
//
// Lock-step (the default): every control step (or every `plan_every` control steps) the planner
// optimises once from the World's state, then the World advances by the control step with the
// new policy. The result depends only on the seed, whatever the machine's speed or thread count.
//
// Real time: the planner optimises continuously on its own thread, each iteration from the latest
// state the World published, while the World advances at the wall clock's rate with whatever
// policy the planner last finished. A slow planner then acts on an older plan instead of slowing
// the World down; how old the plans were is reported (RealtimeStats).
#pragma once

#include <mujoco/mujoco.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "replan/control/cost.h"
#include "replan/control/planner.h"
#include "replan/sim/world.h"

namespace replan {

// How far a real-time motion's planning lagged behind the World.
struct RealtimeStats {
  long plan_iterations = 0;      // iterations the planner finished while the World ran
  long control_steps = 0;        // control steps the World took
  double mean_plan_age_s = 0;    // s: mean over planned control steps of how old the state was
                                 // that the policy in use had been planned from
  double max_plan_age_s = 0;     // s: the largest such age
  double max_behind_s = 0;       // s: the most the World fell behind the wall clock (its own
                                 // stepping, or waiting to change what the planner works on)
  int late_steps = 0;            // control steps that started after their wall-clock time
};

class PlanDriver {
 public:
  // `planner` and `world` must outlive the driver. Real time starts the planner's thread at the
  // first Step(). Lock-step plans at one control step in `plan_every` (the World acts on the
  // last policy in between) and at the first after any change of cost, hand, rollout count or
  // policy, or after a straight step; real time ignores it.
  PlanDriver(Planner& planner, World& world, bool realtime, int plan_every = 1);
  ~PlanDriver();
  PlanDriver(const PlanDriver&) = delete;
  PlanDriver& operator=(const PlanDriver&) = delete;

  // What the planner minimises. Lock-step: `cost` itself (it must outlive its use). Real time:
  // the planner works on a copy, refreshed from `cost` at every Step(), so the caller may change
  // weights and targets between steps.
  void SetCost(const Cost* cost);
  // The World's servo and the planner's copy take the same hand mode.
  void SetGrasp(const HandMode& hand);
  // Rollouts per planning iteration from the next iteration on (Planner::SetRolloutCount).
  void SetRolloutCount(int count);
  // Nominal policy = hold `action` from `time` (used at once, also in real time).
  void ResetPolicy(const Action& action, double time);

  // One control step of `physics_steps` World steps. With `straight`, the World tracks that
  // action and the planner is not consulted (lock-step: not run). False when the World stopped
  // stepping (it diverged).
  bool Step(int physics_steps, const Action* straight = nullptr);

  // Real time: stops the planner's thread once its iteration ends, so the planner may be read;
  // Step() is not called after it. Lock-step: nothing to do.
  void Stop();

  bool realtime() const { return realtime_; }
  // Real time: statistics so far (zeros in lock-step).
  RealtimeStats stats() const;

 private:
  void PlanLoop();
  // Waits until the planner thread is between iterations and holds it there until Resume().
  void Pause();
  void Resume();

  using Clock = std::chrono::steady_clock;

  Planner& planner_;
  World& world_;
  const bool realtime_;
  const int plan_every_;
  int steps_to_plan_ = 0;               // lock-step: control steps until the next iteration

  // Real time only.
  const Cost* source_cost_ = nullptr;   // the caller's cost, copied at every Step()
  Cost planner_cost_;                   // what the planner thread minimises
  Cost pending_cost_;                   // the latest copy, taken up at the next iteration
  bool cost_dirty_ = false;
  mjData* snapshot_ = nullptr;          // the World's latest state, in the planner's model
  mjData* plan_state_ = nullptr;        // the planner thread's copy of it
  bool have_state_ = false;
  SplinePolicy published_;              // the planner's latest policy
  SplinePolicy acting_;                 // the World's copy of it for the current control step
  double published_from_s_ = 0;         // sim time of the state it was planned from
  std::thread thread_;
  mutable std::mutex mutex_;            // snapshot_, pending_cost_, published_, flags, stats_
  std::condition_variable wake_;        // the planner thread: new state, pause or stop
  std::condition_variable idle_;        // the caller: the planner thread is paused
  bool stop_ = false;
  bool pause_requested_ = false;
  bool paused_ = false;
  bool started_ = false;
  Clock::time_point wall_origin_{};
  double sim_origin_s_ = 0;
  double age_sum_s_ = 0;
  long planned_steps_ = 0;              // control steps that acted on a plan
  RealtimeStats stats_;
};

}  // namespace replan
