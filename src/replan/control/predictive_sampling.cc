#include "replan/control/predictive_sampling.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "replan/sim/world.h"

namespace replan {
namespace {

// SplitMix64: a small, allocation-free generator; each rollout seeds its own.
struct Rng {
  uint64_t state;
  uint64_t Next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform() { return (Next() >> 11) * (1.0 / 9007199254740992.0); }
  double Gaussian() {
    double u1 = std::max(Uniform(), 1e-300), u2 = Uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
};

bool RolloutDiverged(const mjModel* m, const mjData* d) {
  if (d->warning[mjWARN_BADQACC].number || d->warning[mjWARN_BADQVEL].number ||
      d->warning[mjWARN_BADQPOS].number) {
    return true;
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return true;
  }
  return false;
}

}  // namespace

// Rollout 0 is the nominal policy; the others cycle through 1, 1/3 and 1/10 of the noise.
double PredictiveSampling::NoiseLevel(int index) {
  static constexpr double kNoiseLevels[3] = {1.0, 1.0 / 3.0, 0.1};
  return index == 0 ? 0 : kNoiseLevels[(index - 1) % 3];
}

PredictiveSampling::PredictiveSampling(const mjModel* model, const Servo& servo,
                                       SamplingSettings settings)
    : settings_(settings), model_(mj_copyModel(nullptr, model)), servo_(servo.Clone()) {
  settings_.num_rollouts = std::max(1, settings_.num_rollouts);
  settings_.num_threads = std::max(1, settings_.num_threads);
  model_->opt.timestep = settings_.rollout_timestep_s;
  if (settings_.rollout_solver_iterations > 0) {
    model_->opt.iterations = settings_.rollout_solver_iterations;
  }
  if (settings_.rollout_solver_tolerance > 0) model_->opt.tolerance = settings_.rollout_solver_tolerance;
  steps_per_rollout_ = std::max(1, static_cast<int>(std::lround(settings_.horizon_s /
                                                                settings_.rollout_timestep_s)));
  for (int w = 0; w < settings_.num_threads; ++w) worker_data_.push_back(mj_makeData(model_));
  if (settings_.freeze_resting_objects) {
    resting_ = std::make_unique<RestingObjects>(model_, settings_.resting);
    if (!resting_->Available()) resting_.reset();
  }
  if (resting_) {
    for (int w = 0; w < settings_.num_threads; ++w) {
      worker_models_.push_back(mj_copyModel(nullptr, model_));
      resting_->Prepare(worker_models_.back());
    }
    worker_frozen_.assign(settings_.num_threads, std::vector<char>(resting_->num_objects(), 0));
    worker_centres_.assign(settings_.num_threads, RestingObjects::Centres(model_->nbody));
  }
  servo_->Reserve(model_, settings_.num_threads);
  nominal_ = SplinePolicy(settings_.spline, settings_.num_knots,
                          settings_.horizon_s * std::clamp(settings_.knot_span, 0.05, 1.0));
  previous_ = nominal_;
  candidates_.assign(settings_.num_rollouts, nominal_);
  costs_.assign(settings_.num_rollouts, 0.0);
  const Action& lo = servo_->lower();
  const Action& hi = servo_->upper();
  for (int i = 0; i < kActionDim; ++i) noise_std_[i] = settings_.noise_scale * (hi[i] - lo[i]);
  pool_ = std::make_unique<ThreadPool>(settings_.num_threads);
  worker_counts_.assign(pool_->num_threads(), WorkerCounts{});
  // Rollouts start in order of their noise, least first: those near the nominal policy tend to
  // be the cheapest, and once one of them has finished it bounds the rest (see Optimize).
  SetRolloutCount(settings_.num_rollouts);
}

void PredictiveSampling::SetRolloutCount(int count) {
  rollouts_ = std::clamp(count, 1, settings_.num_rollouts);
  order_.clear();
  for (int i = 0; i < rollouts_; ++i) order_.push_back(i);
  std::stable_sort(order_.begin(), order_.end(),
                   [](int a, int b) { return NoiseLevel(a) < NoiseLevel(b); });
}

PredictiveSampling::~PredictiveSampling() {
  pool_.reset();
  for (mjData* d : worker_data_) mj_deleteData(d);
  for (mjModel* m : worker_models_) mj_deleteModel(m);
  mj_deleteModel(model_);
}

void PredictiveSampling::Reset(const Action& action, double time) {
  stats_ = {};
  SetRolloutCount(settings_.num_rollouts);
  ResetPolicy(action, time);
}

void PredictiveSampling::ResetPolicy(const Action& action, double time) { nominal_.Hold(action, time); }

void PredictiveSampling::Perturb(int index, SplinePolicy& policy) const {
  Rng rng{settings_.seed * 0x100000001B3ull ^ (static_cast<uint64_t>(stats_.iterations) << 20) ^
          static_cast<uint64_t>(index)};
  rng.Next();
  const Action& lo = servo_->lower();
  const Action& hi = servo_->upper();
  const double level = NoiseLevel(index);
  for (int k = 0; k < policy.num_knots(); ++k) {
    double* knot = policy.knot(k);
    for (int i = 0; i < kActionDim; ++i) {
      if (!servo_->active(i)) continue;
      knot[i] = std::clamp(knot[i] + level * noise_std_[i] * rng.Gaussian(), lo[i], hi[i]);
    }
  }
}

// Sum over knots of the squared change from the previous knot, in units of each dimension's
// range: keeps knots that the horizon barely sees from drifting. The first knot is free: measured
// from the current action too, it frees plans stuck far from a pinned palm but holds back the
// lead a fast carry needs, and carries reverse.
double PredictiveSampling::Roughness(const SplinePolicy& policy) const {
  double sum = 0;
  const Action& lo = servo_->lower();
  const Action& hi = servo_->upper();
  for (int k = 1; k < policy.num_knots(); ++k) {
    for (int i = 0; i < kActionDim; ++i) {
      if (!servo_->active(i)) continue;
      double delta = (policy.knot(k)[i] - policy.knot(k - 1)[i]) / (hi[i] - lo[i]);
      sum += delta * delta;
    }
  }
  return sum;
}

double PredictiveSampling::Rollout(int index, int worker, const mjData* state,
                                   WorkerCounts* counts) {
  mjData* d = worker_data_[worker];
  CopyDynamicState(model_, state, d);
  for (auto& w : d->warning) w.number = 0;
  mjModel* m = model_;
  if (resting_) {
    m = worker_models_[worker];
    worker_frozen_[worker] = frozen_;
    resting_->Apply(m, frozen_);
  }
  const SplinePolicy& policy = candidates_[index];
  const double dt = m->opt.timestep;
  const double roughness = settings_.smoothness_weight * Roughness(policy);
  double total = 0;
  for (int s = 0; s < steps_per_rollout_; ++s) {
    mj_step1(m, d);
    total += cost_->Evaluate(d) * dt;
    ++counts->steps;
    counts->contacts += d->ncon;
    // Every step's cost is >= 0, so the finished total can only be larger: once it is over the
    // cheapest finished rollout's, this one cannot be chosen (see Optimize).
    if (prune_ && total + roughness > best_finished_.load(std::memory_order_relaxed)) {
      return kPruned;
    }
    servo_->Apply(m, d, policy.Evaluate(d->time), worker);
    mj_step2(m, d);
    counts->solver_iterations += d->solver_iter;
    if (resting_) counts->thawed += resting_->Hold(m, d, state, worker_frozen_[worker],
                                                 worker_centres_[worker]);
    if (RolloutDiverged(m, d)) return std::numeric_limits<double>::infinity();
  }
  mj_step1(m, d);  // terminal state's kinematics
  ++counts->steps;
  counts->contacts += d->ncon;
  total += cost_->Evaluate(d) * dt;
  total += roughness;
  return std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
}

double PredictiveSampling::Optimize(const mjData* state) {
  // Warm start: the previous best, re-sampled from now.
  previous_.CopyKnotsFrom(nominal_);
  nominal_.ResampleFrom(previous_, state->time);
  for (int i = 0; i < rollouts_; ++i) {
    candidates_[i].CopyKnotsFrom(nominal_);
    if (i > 0) Perturb(i, candidates_[i]);
  }
  // A rollout is abandoned as soon as its running cost exceeds the cheapest finished one's: the
  // costs are sums of non-negative terms, so it could only end dearer, and the choice (the
  // cheapest, the lowest index among equals) is the same as with every rollout finished. Only
  // which rollouts are cut short depends on the threads' timing, never the chosen policy.
  if (resting_) {  // which objects rest out of reach, from the state's own kinematics
    CopyDynamicState(model_, state, worker_data_[0]);
    mj_kinematics(model_, worker_data_[0]);
    stats_.frozen_objects += resting_->Select(worker_data_[0], frozen_);
  }
  prune_ = settings_.prune_rollouts && cost_->NonNegative();
  best_finished_.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
  std::fill(worker_counts_.begin(), worker_counts_.end(), WorkerCounts{});
  auto start = std::chrono::steady_clock::now();
  pool_->ParallelFor(rollouts_, [&](int job, int worker) {
    const int i = order_[job];
    costs_[i] = Rollout(i, worker, state, &worker_counts_[worker]);
    if (!prune_ || !std::isfinite(costs_[i])) return;
    double seen = best_finished_.load(std::memory_order_relaxed);
    while (costs_[i] < seen &&
           !best_finished_.compare_exchange_weak(seen, costs_[i], std::memory_order_relaxed)) {
    }
  });
  stats_.rollout_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const WorkerCounts& n : worker_counts_) {
    stats_.rollout_steps += n.steps;
    stats_.solver_iterations += n.solver_iterations;
    stats_.contacts += n.contacts;
    stats_.thawed_objects += n.thawed;
  }
  int best = 0;
  stats_.rollouts += rollouts_;
  for (int i = 0; i < rollouts_; ++i) {
    if (costs_[i] == kPruned) {
      ++stats_.pruned_rollouts;
      continue;
    }
    if (!std::isfinite(costs_[i])) ++stats_.diverged_rollouts;
    if (costs_[i] < costs_[best]) best = i;
  }
  nominal_.CopyKnotsFrom(candidates_[best]);
  ++stats_.iterations;
  return costs_[best];
}

}  // namespace replan
