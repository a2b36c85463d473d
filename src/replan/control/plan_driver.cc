#include "replan/control/plan_driver.h"

#include <algorithm>

namespace replan {

PlanDriver::PlanDriver(Planner& planner, World& world, bool realtime, int plan_every)
    : planner_(planner), world_(world), realtime_(realtime), plan_every_(std::max(1, plan_every)) {
  if (!realtime_) return;
  snapshot_ = mj_makeData(planner_.model());
  plan_state_ = mj_makeData(planner_.model());
  published_ = planner_.policy();
}

PlanDriver::~PlanDriver() {
  Stop();
  if (snapshot_) mj_deleteData(snapshot_);
  if (plan_state_) mj_deleteData(plan_state_);
}

void PlanDriver::Stop() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  started_ = false;
}

void PlanDriver::Pause() {
  if (!started_) return;
  std::unique_lock<std::mutex> lock(mutex_);
  pause_requested_ = true;
  wake_.notify_all();
  idle_.wait(lock, [&] { return paused_; });
}

void PlanDriver::Resume() {
  if (!started_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pause_requested_ = false;
  }
  wake_.notify_all();
}

void PlanDriver::SetCost(const Cost* cost) {
  steps_to_plan_ = 0;
  if (!realtime_) {
    planner_.SetCost(cost);
    return;
  }
  Pause();
  source_cost_ = cost;
  planner_cost_ = *cost;
  cost_dirty_ = false;
  planner_.SetCost(&planner_cost_);
  Resume();
}

void PlanDriver::SetGrasp(const HandMode& hand) {
  steps_to_plan_ = 0;
  world_.controller().SetGrasp(hand);
  Pause();
  planner_.servo().SetGrasp(hand);
  Resume();
}

void PlanDriver::ResetPolicy(const Action& action, double time) {
  steps_to_plan_ = 0;
  Pause();
  planner_.ResetPolicy(action, time);
  if (realtime_) {
    std::lock_guard<std::mutex> lock(mutex_);
    published_ = planner_.policy();
    published_from_s_ = time;
  }
  Resume();
}

void PlanDriver::SetRolloutCount(int count) {
  steps_to_plan_ = 0;
  Pause();
  planner_.SetRolloutCount(count);
  Resume();
}

void PlanDriver::PlanLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || pause_requested_ || have_state_; });
    if (stop_) return;
    if (pause_requested_) {
      paused_ = true;
      idle_.notify_all();
      wake_.wait(lock, [&] { return stop_ || !pause_requested_; });
      paused_ = false;
      continue;
    }
    CopyDynamicState(planner_.model(), snapshot_, plan_state_);
    have_state_ = false;
    if (cost_dirty_) {
      planner_cost_ = pending_cost_;
      cost_dirty_ = false;
    }
    lock.unlock();
    planner_.Optimize(plan_state_);
    lock.lock();
    published_ = planner_.policy();
    published_from_s_ = plan_state_->time;
    ++stats_.plan_iterations;
  }
}

bool PlanDriver::Step(int physics_steps, const Action* straight) {
  mjData* d = world_.data();
  if (!realtime_) {
    if (straight) {
      steps_to_plan_ = 0;
    } else if (steps_to_plan_ > 0) {
      --steps_to_plan_;
    } else {
      planner_.Optimize(d);
      steps_to_plan_ = plan_every_ - 1;
    }
    for (int k = 0; k < physics_steps; ++k) {
      if (!world_.Step(straight ? *straight : planner_.ActionAt(d->time))) return false;
    }
    return true;
  }
  // Publish the state (and the cost as the caller has it now) for the planner's next iteration.
  {
    std::lock_guard<std::mutex> lock(mutex_);
    CopyDynamicState(planner_.model(), d, snapshot_);
    have_state_ = true;
    if (source_cost_) {
      pending_cost_ = *source_cost_;
      cost_dirty_ = true;
    }
  }
  if (!started_) {
    wall_origin_ = Clock::now();
    sim_origin_s_ = d->time;
    thread_ = std::thread(&PlanDriver::PlanLoop, this);
    started_ = true;
  } else {
    wake_.notify_all();
  }
  // The step starts when the wall clock reaches its simulated time.
  const double due_s = d->time - sim_origin_s_;
  const double now_s = std::chrono::duration<double>(Clock::now() - wall_origin_).count();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (now_s > due_s) {
      stats_.max_behind_s = std::max(stats_.max_behind_s, now_s - due_s);
      // A millisecond of scheduling jitter is not lateness.
      if (now_s - due_s > 1e-3) ++stats_.late_steps;
    }
    if (!straight) {
      acting_ = published_;
      const double age_s = std::max(0.0, d->time - published_from_s_);
      age_sum_s_ += age_s;
      ++planned_steps_;
      stats_.max_plan_age_s = std::max(stats_.max_plan_age_s, age_s);
    }
    ++stats_.control_steps;
  }
  if (now_s < due_s) std::this_thread::sleep_for(std::chrono::duration<double>(due_s - now_s));
  for (int k = 0; k < physics_steps; ++k) {
    if (!world_.Step(straight ? *straight : acting_.Evaluate(d->time))) return false;
  }
  return true;
}

RealtimeStats PlanDriver::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  RealtimeStats out = stats_;
  if (planned_steps_ > 0) out.mean_plan_age_s = age_sum_s_ / planned_steps_;
  return out;
}

}  // namespace replan
