// Predictive sampling: a spline policy over the horizon; each iteration rolls out the nominal
// and noisy copies of it from the current state and keeps the cheapest (greedy), warm-started
// by re-sampling the previous best from the current time.
#pragma once

#include <mujoco/mujoco.h>

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "replan/control/cost.h"
#include "replan/control/planner.h"
#include "replan/control/resting_objects.h"
#include "replan/control/spline.h"
#include "replan/control/thread_pool.h"
#include "replan/sim/servo.h"

namespace replan {

struct SamplingSettings {
  int num_rollouts = 60;              // nominal + (num_rollouts - 1) noisy rollouts per iteration
  double horizon_s = 0.5;             // s: length of each rollout
  int num_knots = 7;                  // spline knots over the horizon
  double knot_span = 0.6;             // knots cover this fraction of the horizon; the last is
                                      // held to its end, so every knot still moves the cost
  SplineKind spline = SplineKind::kLinear;  // zero | linear | cubic interpolation
  double noise_scale = 0.1;           // Gaussian noise std as a fraction of each action range;
                                      // rollouts cycle through 1, 1/3 and 1/10 of it, so the
                                      // planner both explores and refines
  double smoothness_weight = 0.05;    // cost per squared knot-to-knot change (in action ranges)
  double rollout_timestep_s = 0.009;  // s: physics step inside rollouts (the World uses its own)
  int rollout_solver_iterations = 0;  // constraint-solver iterations inside rollouts (0: the
                                      // scene's own setting)
  double rollout_solver_tolerance = 0;  // constraint-solver tolerance inside rollouts (0: the
                                        // scene's own setting)
  int num_threads = 2;                // rollout threads, including the caller
  uint64_t seed = 0;                  // noise seed; same seed + thread count -> same result
  bool prune_rollouts = true;         // abandon a rollout once its running cost exceeds the
                                      // cheapest finished one's (the same policy is chosen)
  bool freeze_resting_objects = false;  // objects at rest far from what moves are frozen in the
                                        // rollouts, until something comes near (RestingObjects)
  RestingObjectSettings resting;
};

class PredictiveSampling : public Planner {
 public:
  // `model` is copied (with the rollout timestep and solver options); hidden mechanisms of the
  // World are not. `servo` is cloned: the planner owns its copy. Every buffer is allocated here.
  PredictiveSampling(const mjModel* model, const Servo& servo, SamplingSettings settings);
  ~PredictiveSampling() override;
  PredictiveSampling(const PredictiveSampling&) = delete;
  PredictiveSampling& operator=(const PredictiveSampling&) = delete;

  // Statistics to zero, all the rollouts allocated, the nominal policy holding `action`: the
  // noise drawn from here on is what a new planner with the same seed would draw.
  void Reset(const Action& action, double time) override;
  // Uses `cost` (kept by pointer; it must outlive the planner's use of it).
  void SetCost(const Cost* cost) override { cost_ = cost; }
  // The planner's copy of the servo (to configure it like the World's, e.g. the grasp frame).
  Servo& servo() override { return *servo_; }
  // Rolls out `count` policies per iteration from now on (1 up to settings().num_rollouts, the
  // number allocated): the nominal and the first count - 1 noisy ones, whose noise is the same as
  // with all of them.
  void SetRolloutCount(int count) override;
  int rollout_count() const { return rollouts_; }
  // Nominal policy = hold `action` from `time`.
  void ResetPolicy(const Action& action, double time) override;
  // One planning iteration from the state in `state`; returns the best rollout cost.
  double Optimize(const mjData* state) override;
  // The nominal policy's action at `time`.
  Action ActionAt(double time) const override { return nominal_.Evaluate(time); }
  // The nominal policy.
  const SplinePolicy& policy() const override { return nominal_; }

  const SamplingSettings& settings() const { return settings_; }
  const SamplingStats& stats() const override { return stats_; }
  const mjModel* model() const override { return model_; }

 private:
  // What one worker counted in an iteration's rollouts.
  struct WorkerCounts {
    long steps = 0;              // physics steps
    long solver_iterations = 0;  // constraint-solver iterations over them
    long contacts = 0;           // contacts over them
    long thawed = 0;             // frozen objects that thawed in them
  };
  // The rollout's cost, or kPruned when it was abandoned; adds what it stepped to `counts`.
  double Rollout(int index, int worker, const mjData* state, WorkerCounts* counts);
  static constexpr double kPruned = std::numeric_limits<double>::max();
  static double NoiseLevel(int index);
  void Perturb(int index, SplinePolicy& policy) const;
  double Roughness(const SplinePolicy& policy) const;

  SamplingSettings settings_;
  mjModel* model_ = nullptr;
  std::unique_ptr<Servo> servo_;
  const Cost* cost_ = nullptr;
  std::vector<mjData*> worker_data_;
  // With freeze_resting_objects: each worker's copy of the model (its collision masks change
  // per rollout), which objects the iteration froze, and which are still frozen per worker.
  std::unique_ptr<RestingObjects> resting_;
  std::vector<mjModel*> worker_models_;
  std::vector<char> frozen_;
  std::vector<std::vector<char>> worker_frozen_;
  std::vector<RestingObjects::Centres> worker_centres_;
  std::vector<SplinePolicy> candidates_;
  std::vector<double> costs_;
  SplinePolicy nominal_, previous_;
  Action noise_std_{};
  int steps_per_rollout_ = 0;
  std::unique_ptr<ThreadPool> pool_;
  SamplingStats stats_;
  int rollouts_ = 0;                       // rollouts per iteration now
  std::vector<int> order_;                 // rollout indices in the order they start
  std::vector<WorkerCounts> worker_counts_;  // what each worker stepped this iteration
  bool prune_ = false;                     // this iteration abandons dear rollouts
  std::atomic<double> best_finished_{0};   // the cheapest finished rollout's cost so far
};

}  // namespace replan
