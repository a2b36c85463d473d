#include "replan/control/motion_controller.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "replan/sim/frames.h"
#include "replan/sim/robot.h"

namespace replan {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Stages a carry from the World's state, once per control step: reach the object with the
// gripper open, close it once the palm is at the object, and carry (the program's own terms
// plus clearance) while both fingers hold it. The stage fixes the gripper's command instead of
// leaving it to the sampler: a sampled opening costs nothing until the fingers move, so the hand
// can arrive with them partly open, and an object wedged between the fingertips is lifted by its
// top edges and falls.
class CarryStager {
 public:
  CarryStager(Cost& cost, const Scene& scene, const MotionSettings& settings)
      : cost_(cost), settings_(settings), active_(cost.carry().object >= 0) {
    for (const auto& t : cost.terms()) base_weights_.push_back(t.weight);
    if (active_) {
      // Closing on a finger's touch is for an object grasped by its body from above; a part
      // approached along its frame from the side is touched long before the palm is at it, and
      // closing then shuts the hand short of the part.
      const CostTerm& palm = cost.terms()[cost.carry().palm_term];
      close_on_touch_ = palm.a.part == nullptr && palm.b.part == nullptr;
      // A box grasped by its body is gripped to its width less a squeeze, as a real gripper's
      // grasp(width, force) does: commanded shut, the light fingers' soft contacts let the full
      // grip force drive them deep into the box, which then squirts out sideways between the
      // pads.
      const SceneObject& o = scene.objects()[cost.carry().object];
      const int fits = FitsBetweenFingers(scene, o);
      double width = std::numeric_limits<double>::infinity();
      for (int axis = 0; axis < 2; ++axis) {
        if (fits & (1 << axis)) width = std::min(width, 2 * o.half_extents[axis]);
      }
      const double open = 2 * scene.robot().finger_open_m;
      if (close_on_touch_ && std::isfinite(width)) {
        grip_ = std::max(0.0, (width - settings.carry_grip_squeeze_m) / open);
      }
    }
  }

  // Re-weights the terms for the current stage; returns the gripper opening it fixes (0
  // closed .. 1 open), or -1 when there is no carry.
  double Update(const World& world) {
    if (!active_) return -1;
    const Carry& c = cost_.carry();
    auto& terms = cost_.mutable_terms();
    const mjData* d = world.data();
    const CostTerm& palm = terms[c.palm_term];
    const mjtNum* palm_a = PointPosition(d, palm.a);
    const mjtNum* palm_b = PointPosition(d, palm.b);
    const double palm_distance = mju_dist3(palm_a, palm_b);
    const int touching = world.FingersTouching(c.object);
    const bool holding = touching == 2;
    holding_ = holding;
    terms[c.carry_term].weight = holding ? base_weights_[c.carry_term] : 0;
    if (c.clearance_term >= 0) terms[c.clearance_term].weight = holding ? 1.0 : 0;
    if (c.lift_term >= 0) terms[c.lift_term].weight = holding ? settings_.carry_lift_weight : 0;
    if (c.support_term >= 0) terms[c.support_term].weight = holding ? 1.0 : 0;
    if (c.entry_term >= 0) terms[c.entry_term].weight = holding ? 1.0 : 0;
    if (c.reach_term >= 0) terms[c.reach_term].weight = holding ? 0 : 1.0;
    // Closing starts at the object, or as soon as a finger touches it with the palm near: an
    // open finger against a box shoves it along, and the palm's distance to its target then
    // stays where it is, so the planner has nothing to prefer and the box wanders. It goes on
    // while the palm stays near (the closing fingers nudge the object); the hand opens again
    // once it has clearly missed.
    // Only a finger beside it counts: one resting on its top, closed, pinches the top edges, and
    // an object lifted by its edges is lost.
    // And only a finger centred on the object's face: the fingers centre it along their closing
    // axis (the palm's y) as they close, but not across it; closed off the middle along the
    // palm's x, the pads catch the box's edge, turn it and hold it by a corner.
    const double near = 3 * settings_.carry_grasp_distance_m;
    const double below = std::abs(palm_a[2] - palm_b[2]);
    const mjtNum* palm_x = d->site_xmat + 9 * world.scene().robot().palm_site;  // first column
    const double across = std::abs((palm_b[0] - palm_a[0]) * palm_x[0] +
                                   (palm_b[1] - palm_a[1]) * palm_x[3] +
                                   (palm_b[2] - palm_a[2]) * palm_x[6]);
    const bool beside = close_on_touch_ && touching > 0 &&
                        below < settings_.carry_grasp_distance_m &&
                        across < settings_.carry_grasp_distance_m;
    // And once the palm is over a box between walls and low enough that the pads reach
    // CarryShapingSettings::grip_depth_m down its faces (Carry::grip_height_m): between walls
    // the hand's body meets them before the palm is within carry_grasp_distance_m of the box's
    // centre, and the open hand would stand over the box until it drifted into it.
    bool around = false;
    if (c.reach_term >= 0 && c.walled) {
      const CostTerm& reach = terms[c.reach_term];  // from the palm (a) to the box (b)
      const mjtNum *hand = PointPosition(d, reach.a), *box = PointPosition(d, reach.b);
      const AxesOffset off = HorizontalOffsetAlongAxes(palm_x, box[0] - hand[0], box[1] - hand[1]);
      around = off.y < reach.near_m && across < settings_.carry_grasp_distance_m &&
               hand[2] - box[2] < c.grip_height_m;
    }
    if (holding || palm_distance < settings_.carry_grasp_distance_m || around ||
        (beside && palm_distance < near)) {
      closing_ = true;
    } else if (palm_distance > near) {
      closing_ = false;
    }
    return closing_ ? grip_ : 1;
  }

  // Both fingers held the carried object at the last Update.
  bool holding() const { return holding_; }
  // Neither holding nor closing at the last Update: the open hand is on its way to the object.
  bool reaching() const { return !holding_ && !closing_; }

 private:
  Cost& cost_;
  const MotionSettings& settings_;
  bool active_;
  bool closing_ = false;
  bool holding_ = false;
  bool close_on_touch_ = false;
  double grip_ = 0;  // the opening commanded while closing
  std::vector<double> base_weights_;
};

// The yaw a hand keeps once it holds the body it squared itself to. Following the body's faces
// instead, the hand turns with the body when it slips, and then turns further, until the long
// hand can jam across an opening. With a preferred yaw (the fingers closing along the way the
// object goes), the hand turns the held object to it: kept at the face it closed on, which can be
// up to 45 degrees off that way, the 20 cm hand can jam in the opening instead. Else it keeps
// the face it closed on. Modulo the hand's half turn, the one nearest the palm's yaw now.
double HeldYaw(World& world, const HandMode& hand) {
  const mjData* d = world.data();
  if (!hand.has_preferred_yaw) return world.controller().TopDownYaw(d, 0);
  const double now = world.controller().CurrentAction(d)[3];
  return hand.preferred_yaw_rad + M_PI * std::round((now - hand.preferred_yaw_rad) / M_PI);
}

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

// A term about the scene alone (an articulation's joint, where an object is), not about the
// robot's own hand: the retract leaves the hand's targets behind by design, but must leave these
// as the program left them.
static bool AboutTheSceneAlone(const CostTerm& t) {
  if (t.kind == TermKind::kGripper) return false;
  auto on_robot = [](const PointRef& p) { return p.id >= 0 && p.object < 0; };
  return !on_robot(t.a) && (t.b_fixed || !on_robot(t.b));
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

MotionResult MotionController::Run(World& world, const std::string& text, const ProgressFn& progress,
                                   const FrameFn& frame) {
  ParseResult parsed = ParseRewardProgram(text, NamesOf(world.scene()));
  if (!parsed.ok()) {
    MotionResult result;
    result.reason = MotionReason::kInvalidProgram;
    result.detail = FormatProgramErrors(parsed.errors());
    return result;
  }
  return Run(world, parsed.program(), progress, frame);
}

MotionResult MotionController::Run(World& world, const RewardProgram& program,
                                   const ProgressFn& progress, const FrameFn& frame) {
  const auto wall_start = Clock::now();
  const MotionSettings& s = settings_;
  MotionResult result;
  mjData* d = world.data();
  const mjModel* m = world.model();
  mj_kinematics(m, d);

  Cost cost = Cost::Compile(program, world.scene(), d);
  if (s.carry_shaping) cost.AddCarryShaping(world.scene(), world.data(), s.shaping);
  CarryStager stager(cost, world.scene(), s);
  // Reported costs are without weights: stages re-weight terms while they run.
  for (int i = 0; i < static_cast<int>(cost.terms().size()); ++i) {
    result.terms.push_back({cost.terms()[i].label, cost.terms()[i].primary,
                            cost.UnweightedTermCost(d, i), 0});
  }

  // The planner plans on the scene's model: the World's hidden mechanisms are not in it.
  PredictiveSampling planner(world.scene().model(), world.controller(), s.sampling);
  PlanDriver driver(planner, world, s.realtime);
  HandMode hand = cost.grasp(d, s.carry_grasp_distance_m);
  // The floor and the stand-off are for the open hand only.
  const int reach_body = hand.descend_body;
  const double standoff = hand.frame_standoff_m;
  driver.SetGrasp(hand);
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
      HandMode next = hand;
      next.gripper = stager.Update(world);
      next.has_fixed_yaw = hand.align_body >= 0 && stager.holding();
      if (next.has_fixed_yaw && !hand.has_fixed_yaw) next.fixed_yaw_rad = HeldYaw(world, hand);
      next.descend_body = stager.reaching() ? reach_body : -1;
      next.frame_standoff_m = stager.reaching() ? standoff : 0;
      if (!(next == hand)) {
        hand = next;
        driver.SetGrasp(hand);
      }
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
        double wall = Seconds(attempt_wall);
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
  if (s.retract && !world.diverged()) {
    Retract(world, driver, cost, hand, progress, frame);
    result.retracted = true;
    mj_kinematics(m, d);
  }
  driver.Stop();
  for (int i = 0; i < static_cast<int>(cost.terms().size()); ++i) {
    result.terms[i].after_retract_cost =
        result.retracted ? cost.UnweightedTermCost(d, i) : result.terms[i].end_cost;
  }
  const int primary = cost.primary_index();
  result.held_after_retract =
      result.success && (!result.retracted || primary < 0 ||
                         !AboutTheSceneAlone(cost.terms()[primary]) ||
                         result.terms[primary].after_retract_cost <= s.success_cost);
  if (driver.realtime()) {
    result.realtime = true;
    result.realtime_stats = driver.stats();
  }
  result.rollout_steps = planner.stats().rollout_steps;
  result.rollouts = planner.stats().rollouts;
  result.pruned_rollouts = planner.stats().pruned_rollouts;
  result.max_speed_ratio = std::max(result.max_speed_ratio, world.max_speed_ratio());
  result.total_sim_time_s = d->time - sim_start;
  result.wall_time_s = Seconds(wall_start);
  return result;
}

void MotionController::Retract(World& world, PlanDriver& driver, const Cost& program_cost,
                               const HandMode& program_hand, const ProgressFn& progress,
                               const FrameFn& frame) {
  const MotionSettings& s = settings_;
  mjData* d = world.data();
  const mjModel* m = world.model();
  // The last primary term keeps its weight (a door held open stays open).
  Cost retract;
  int hold_term = -1;  // the held primary, when it is about the scene alone
  if (program_cost.primary_index() >= 0) {
    CostTerm hold = program_cost.terms()[program_cost.primary_index()];
    hold.weight = s.retract_hold_weight;
    const bool guarded = AboutTheSceneAlone(hold);
    const int index = retract.AddTerm(hold);
    if (guarded) hold_term = index;
  }
  CostTerm pose;
  pose.kind = TermKind::kMinimizeDistance;
  pose.label = "retract";
  pose.a = *world.scene().FindPoint("palm");
  pose.b_fixed = true;
  pose.fixed_b = s.retract_position;
  pose.weight = s.retract_weight;
  const int pose_term = retract.AddTerm(pose);

  driver.SetCost(&retract);
  if (s.retract_rollouts > 0) driver.SetRolloutCount(s.retract_rollouts);
  // The hand opens and backs off as the program held it, and only then turns to point down:
  // turned at once, a hand with a bar handle between its fingers can hook itself into the loop
  // of bar and standoffs, fingers down, and stay there.
  HandMode withdraw = program_hand;
  withdraw.gripper = 1;
  // Pointing down, the hand keeps the yaw nearest to how it is held then rather than wander: left
  // free (the pose term does not see it), the planner's sampled yaws swing the palm, and with
  // the wrist's pitch joint at its limit the arm rolls its base and shoulder onto theirs on the
  // way to the pose. Turned to the home yaw at once, or to the action's yaw (which a hand held
  // by a grasp frame never followed), the turning hand can sweep what it just opened back: the
  // joint leg at the end turns it home.
  HandMode open_hand;
  open_hand.gripper = 1;
  open_hand.has_fixed_yaw = true;
  driver.SetGrasp(withdraw);
  driver.ResetPolicy(world.controller().CurrentAction(d), d->time);

  // Waypoints: back off along the gripper's approach axis, rise above everything nearby when
  // the space over the hand is free (a swung-open door stands between many grasps and the
  // retract pose), then go to the retract pose.
  const int palm_site = world.scene().robot().palm_site;
  const mjtNum* palm = d->site_xpos + 3 * palm_site;
  const mjtNum* mat = d->site_xmat + 9 * palm_site;
  std::array<double, 3> back = {palm[0] - s.retract_back_off_m * mat[2],
                                palm[1] - s.retract_back_off_m * mat[5],
                                palm[2] - s.retract_back_off_m * mat[8]};
  // The first leg holds the hand where it is until the fingers are open: withdrawing with them
  // still closed lifts a placed object along and drops it off its place.
  const std::array<double, 3> here = {palm[0], palm[1], palm[2]};
  std::vector<std::array<double, 3>> waypoints = {here, back};
  const size_t legs_as_held = waypoints.size();  // then the hand points down
  const mjtNum up[3] = {0, 0, 1};
  int hit = -1;
  const double room = s.retract_clear_height_m - back[2];
  if (room > 0) {
    const mjtNum distance = mj_ray(m, d, back.data(), up, kSceneGeomGroups, 1, -1, &hit);
    if (distance < 0 || distance > room + 0.05) {
      // Up, across at that height, then down onto the pose: going down and across at once
      // sweeps the hand through what stands below the clear height (a swung-open door's top
      // edge) and pushes it.
      waypoints.push_back({back[0], back[1], s.retract_clear_height_m});
      waypoints.push_back(
          {s.retract_position[0], s.retract_position[1], s.retract_clear_height_m});
    }
  }
  waypoints.push_back(s.retract_position);

  const auto wall = Clock::now();
  const double sim = d->time;
  int step = 0;
  // One leg towards `to`: `budget` control steps, each action the planner's or the straight line
  // `straight` the servo tracks, until the palm is within 3 cm of `to` (or, `until_open`, until
  // the fingers are open; with a joint target, until every joint is within 0.02 rad of it).
  // False when the World diverged.
  const Robot& robot = world.scene().robot();
  auto arrived_at = [&](const std::array<double, 3>& to, int i, bool until_open) {
    if (until_open) return d->qpos[robot.finger_qpos_adr[0]] >= 0.9 * robot.finger_open_m;
    const std::vector<double>& joints = world.controller().grasp().joint_target;
    if (joints.empty()) return i > 10 && mju_dist3(palm, to.data()) < 0.03;
    for (int j = 0; j < kArmDof; ++j) {
      if (std::abs(d->qpos[robot.qpos_adr[j]] - joints[j]) > 0.02) return false;
    }
    return true;
  };
  // A tracked leg sees nothing in its way: once it has undone more than retract_hold_tolerance of
  // the held term (the arm's links sweeping an opened door's leaf shut on the way down), the rest
  // of the leg is planned, where the held term's weight keeps the arm off what it holds.
  auto held = [&] { return hold_term >= 0 ? retract.UnweightedTermCost(d, hold_term) : 0.0; };
  auto leg = [&](const std::array<double, 3>& to, int budget, const Action* straight,
                 bool until_open) {
    retract.mutable_terms()[pose_term].fixed_b = to;
    const double held_at_start = held();
    for (int i = 0; i < budget; ++i, ++step) {
      if (straight && hold_term >= 0 && held() > held_at_start + s.retract_hold_tolerance) {
        // The joint leg moves the joints whatever the plan: it stops where it is.
        if (!world.controller().grasp().joint_target.empty()) break;
        straight = nullptr;
        driver.ResetPolicy(world.controller().CurrentAction(d), d->time);
      }
      if (!driver.Step(s.physics_steps_per_control, straight)) return false;
      mj_kinematics(m, d);
      if (frame) frame(world);
      if (progress) {
        double wall_s = Seconds(wall);
        progress({0, step, retract.TermCost(d, pose_term), retract.Evaluate(d),
                  wall_s > 0 ? (d->time - sim) / wall_s : 0, true});
      }
      if (arrived_at(to, i, until_open)) break;
    }
    return true;
  };
  auto start_leg = [&](size_t w) {
    if (w == legs_as_held && !(withdraw == open_hand)) {  // backed off: point down from here
      open_hand.fixed_yaw_rad = NearestTopDownYaw(d->site_xmat + 9 * palm_site);
      driver.SetGrasp(open_hand);
      driver.ResetPolicy(world.controller().CurrentAction(d), d->time);
    }
  };
  for (size_t w = 0; w + 1 < waypoints.size(); ++w) {
    start_leg(w);
    if (!leg(waypoints[w], s.retract_waypoint_steps, nullptr, w == 0)) return;
  }
  // Down from the clear height, the last leg is a straight line the servo tracks, not a plan:
  // planned, its palm targets wander back towards what the held primary term is about, and its
  // budget can run out short of the pose; tracking every leg instead disturbs what the primary
  // holds. From a hand that could not rise (under a shelf, inside a container) it stays
  // planned: tracked straight out, the hand can drag what it just placed out with it.
  start_leg(waypoints.size() - 1);
  const bool rose = waypoints.size() > legs_as_held + 1;
  const Action current = world.controller().CurrentAction(d);
  const std::array<double, 3>& pose_at = waypoints.back();
  const Action straight = {pose_at[0], pose_at[1], pose_at[2], current[3], 1.0};
  if (!leg(pose_at, s.retract_steps, rose ? &straight : nullptr, false)) return;

  // Last, out of whatever it reached into, the joints go straight to the pose's posture nearest
  // home: the palm-space legs can end with the arm rolled onto its joint limits short of the
  // pose, a posture from which the next program's palm may not reach its target.
  const std::vector<double> posture =
      world.controller().PostureAt(m, s.retract_position, robot.home_palm_yaw);
  if (posture.empty() || palm[2] < s.retract_position[2] - s.retract_joint_below_m) return;
  HandMode joints = open_hand;
  joints.joint_target = posture;
  driver.SetGrasp(joints);
  leg(pose_at, s.retract_joint_steps, &straight, false);
  driver.SetGrasp(open_hand);
}

}  // namespace replan
