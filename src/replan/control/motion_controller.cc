#include "replan/control/motion_controller.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "replan/control/carry/carry_stages.h"
#include "replan/control/carry/retract.h"
#include "replan/sim/frames.h"
#include "replan/sim/robot.h"

namespace replan {
namespace {

using Clock = std::chrono::steady_clock;

// Points of a motion's cost curve in its result: enough for a plot, small in a trace.
constexpr size_t kCostCurvePoints = 200;

}  // namespace

std::vector<CostSample> ThinCurve(const std::vector<CostSample>& curve, size_t max_points) {
  if (curve.size() <= max_points || max_points < 2) return curve;
  std::vector<CostSample> out;
  out.reserve(max_points);
  const double stride = static_cast<double>(curve.size() - 1) / static_cast<double>(max_points - 1);
  for (size_t i = 0; i < max_points; ++i) out.push_back(curve[static_cast<size_t>(i * stride + 0.5)]);
  return out;
}

const char* MotionReasonName(MotionReason reason) {
  switch (reason) {
    case MotionReason::kConverged: return "converged";
    case MotionReason::kTimeout: return "timeout";
    case MotionReason::kStalled: return "stalled";
    case MotionReason::kDiverged: return "diverged";
    case MotionReason::kInvalidProgram: return "invalid program";
  }
  return "?";
}

MotionController::MotionController(World& world, MotionSettings settings)
    : world_(world),
      settings_(std::move(settings)),
      // The planner plans on the scene's model: the World's hidden mechanisms are not in it.
      planner_(std::make_unique<PredictiveSampling>(world.scene().model(), world.controller(),
                                                    settings_.sampling)) {}

MotionResult MotionController::Run(const std::string& text, const ProgressFn& progress,
                                   const FrameFn& frame) {
  World& world = world_;
  ParseResult parsed = ParseRewardProgram(text, NamesOf(world.scene()));
  if (!parsed.ok()) {
    MotionResult result;
    result.reason = MotionReason::kInvalidProgram;
    result.detail = FormatProgramErrors(parsed.errors());
    return result;
  }
  return Run(parsed.program(), progress, frame);
}

MotionResult MotionController::Run(const RewardProgram& program, const ProgressFn& progress,
                                   const FrameFn& frame) {
  const auto wall_start = Clock::now();
  World& world = world_;
  const MotionSettings& s = settings_;
  MotionResult result;
  mjData* d = world.data();
  const mjModel* m = world.model();
  mj_kinematics(m, d);

  Cost cost = Cost::Compile(program, world.scene(), d);
  const CarryPlan plan(cost, world.scene(), d, s.shaping, s.carry_shaping);
  // Reported costs are without weights: stages re-weight terms while they run.
  for (int i = 0; i < static_cast<int>(cost.terms().size()); ++i) {
    result.terms.push_back({cost.terms()[i].label, cost.terms()[i].primary,
                            cost.UnweightedTermCost(d, i), 0});
  }

  Planner& planner = *planner_;
  planner.Reset(world.controller().CurrentAction(d), d->time);
  PlanDriver driver(planner, world, s.realtime, s.plan_every);
  CarryStages stages(cost, plan.carry(), world.scene(), s.carry,
                     plan.grasp(d, s.carry.grasp_distance_m));
  driver.SetGrasp(stages.hand());
  driver.SetCost(&cost);
  world.ClearStatistics();

  const double control_dt = s.physics_steps_per_control * m->opt.timestep;
  int max_steps = s.max_steps_per_attempt;
  if (program.duration_s) {
    max_steps = std::max(s.warmup_steps + 1,
                         std::min(max_steps, static_cast<int>(*program.duration_s / control_dt)));
  }
  const double sim_start = d->time;
  std::vector<CostSample> curve;
  bool done = false;
  bool stalled = false;  // the last attempt ended for lack of progress
  for (int attempt = 1; attempt <= s.max_attempts && !done; ++attempt) {
    result.attempts = attempt;
    driver.ResetPolicy(world.controller().CurrentAction(d), d->time);
    ProgressMonitor monitor(s.stop);
    const auto attempt_wall = Clock::now();
    const double attempt_sim = d->time;
    stalled = false;
    result.attempt_steps.push_back(0);
    for (int step = 0; step < max_steps; ++step) {
      if (stages.Update(world)) driver.SetGrasp(stages.hand());
      driver.Step(s.physics_steps_per_control);
      ++result.control_steps;
      ++result.attempt_steps.back();
      if (world.diverged()) {
        result.reason = MotionReason::kDiverged;
        result.detail = world.divergence();
        done = true;
        break;
      }
      mj_kinematics(m, d);
      // Success is judged on the primary term itself, whatever weight a stage gives it now.
      const double primary = cost.primary_index() >= 0
                                 ? cost.UnweightedTermCost(d, cost.primary_index())
                                 : cost.Evaluate(d);
      const double total = cost.Evaluate(d);
      curve.push_back({d->time - sim_start, primary, total});
      if (frame) frame(world);
      if (progress) {
        double wall = WallSecondsSince(attempt_wall);
        progress({attempt, step, primary, total, wall > 0 ? (d->time - attempt_sim) / wall : 0, false});
      }
      if (step + 1 >= s.warmup_steps && primary <= s.success_cost) {
        result.success = true;
        result.reason = MotionReason::kConverged;
        done = true;
        break;
      }
      if (monitor.Add(primary, total)) {
        stalled = true;  // this attempt stopped improving
        break;
      }
    }
  }
  if (!result.success && result.reason != MotionReason::kDiverged) {
    result.reason = stalled ? MotionReason::kStalled : MotionReason::kTimeout;
  }
  result.sim_time_s = d->time - sim_start;
  result.cost_curve = ThinCurve(curve, kCostCurvePoints);
  result.step_costs = std::move(curve);
  mj_kinematics(m, d);
  for (int i = 0; i < static_cast<int>(cost.terms().size()); ++i) {
    result.terms[i].end_cost = cost.UnweightedTermCost(d, i);
  }
  result.touched = world.TouchedObjects();
  result.max_speed_ratio = world.max_speed_ratio();
  if (s.retract.enabled && !world.diverged()) {
    RunRetract(world, driver, s.retract, s.physics_steps_per_control, cost, stages.hand(),
               progress, frame);
    result.retracted = true;
    mj_kinematics(m, d);
  }
  driver.Stop();
  for (int i = 0; i < static_cast<int>(cost.terms().size()); ++i) {
    result.terms[i].after_retract_cost =
        result.retracted ? cost.UnweightedTermCost(d, i) : result.terms[i].end_cost;
  }
  const int primary = cost.primary_index();
  if (!result.success && s.success_after_retract && result.retracted && primary >= 0 &&
      result.reason != MotionReason::kDiverged && AboutTheSceneAlone(cost.terms()[primary]) &&
      result.terms[primary].after_retract_cost <= s.success_cost) {
    // What the program was for stands achieved in the World: judged there, it is a success.
    result.detail = std::string("primary term met during the retract (the program ended: ") +
                    MotionReasonName(result.reason) + ")";
    result.success = true;
    result.met_by_retract = true;
    result.reason = MotionReason::kConverged;
  }
  result.held_after_retract =
      result.success && (!result.retracted || primary < 0 ||
                         !AboutTheSceneAlone(cost.terms()[primary]) ||
                         result.terms[primary].after_retract_cost <= s.success_cost);
  if (driver.realtime()) {
    result.realtime = true;
    result.realtime_stats = driver.stats();
  }
  result.planner = planner.stats();
  result.max_speed_ratio = std::max(result.max_speed_ratio, world.max_speed_ratio());
  result.total_sim_time_s = d->time - sim_start;
  result.wall_time_s = WallSecondsSince(wall_start);
  return result;
}

}  // namespace replan
