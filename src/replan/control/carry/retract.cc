#include "replan/control/carry/retract.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "replan/sim/frames.h"
#include "replan/sim/robot.h"

namespace replan {

void RunRetract(World& world, PlanDriver& driver, const RetractSettings& s, int physics_steps,
                const Cost& program_cost, const HandMode& program_hand,
                const ProgressFn& progress, const FrameFn& frame) {
  mjData* d = world.data();
  const mjModel* m = world.model();
  // The last primary term keeps its weight (a door held open stays open).
  Cost retract;
  int hold_term = -1;  // the held primary, when it is about the scene alone
  if (program_cost.primary_index() >= 0) {
    CostTerm hold = program_cost.terms()[program_cost.primary_index()];
    hold.weight = s.hold_weight;
    const bool guarded = AboutTheSceneAlone(hold);
    const int index = retract.AddTerm(hold);
    if (guarded) hold_term = index;
  }
  CostTerm pose;
  pose.kind = TermKind::kMinimizeDistance;
  pose.label = "retract";
  pose.a = *world.scene().FindPoint("palm");
  pose.b_fixed = true;
  pose.fixed_b = s.position;
  pose.weight = s.weight;
  const int pose_term = retract.AddTerm(pose);

  driver.SetCost(&retract);
  if (s.rollouts > 0) driver.SetRolloutCount(s.rollouts);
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
  auto backed_off = [&](double by) {
    return std::array<double, 3>{palm[0] - by * mat[2], palm[1] - by * mat[5],
                                 palm[2] - by * mat[8]};
  };
  std::array<double, 3> back = backed_off(s.back_off_m);
  const mjtNum up[3] = {0, 0, 1};
  if (std::abs(mat[8]) < M_SQRT1_2) {
    // Held from the side: on along the approach axis until nothing low stands above the hand.
    constexpr double kStep = 0.02;  // m
    for (double by = s.back_off_m; by <= s.back_off_max_m + 1e-9; by += kStep) {
      back = backed_off(by);
      int geom = -1;
      const mjtNum above = mj_ray(m, d, back.data(), up, kSceneGeomGroups, 1, -1, &geom);
      if (above < 0 || above >= s.out_headroom_m) break;
    }
  }
  // The first leg holds the hand where it is until the fingers are open: withdrawing with them
  // still closed lifts a placed object along and drops it off its place.
  const std::array<double, 3> here = {palm[0], palm[1], palm[2]};
  std::vector<std::array<double, 3>> waypoints = {here, back};
  const size_t legs_as_held = waypoints.size();  // then the hand points down
  int hit = -1;
  const double room = s.clear_height_m - back[2];
  if (room > 0) {
    const mjtNum distance = mj_ray(m, d, back.data(), up, kSceneGeomGroups, 1, -1, &hit);
    if (distance < 0 || distance > room + 0.05) {
      // Up, across at that height, then down onto the pose: going down and across at once
      // sweeps the hand through what stands below the clear height (a swung-open door's top
      // edge) and pushes it.
      waypoints.push_back({back[0], back[1], s.clear_height_m});
      waypoints.push_back(
          {s.position[0], s.position[1], s.clear_height_m});
    }
  }
  waypoints.push_back(s.position);

  const auto wall = std::chrono::steady_clock::now();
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
      if (straight && hold_term >= 0 && held() > held_at_start + s.hold_tolerance) {
        // The joint leg moves the joints whatever the plan: it stops where it is.
        if (!world.controller().grasp().joint_target.empty()) break;
        straight = nullptr;
        driver.ResetPolicy(world.controller().CurrentAction(d), d->time);
      }
      if (!driver.Step(physics_steps, straight)) return false;
      mj_kinematics(m, d);
      if (frame) frame(world);
      if (progress) {
        double wall_s = WallSecondsSince(wall);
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
    if (!leg(waypoints[w], s.waypoint_steps, nullptr, w == 0)) return;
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
  if (!leg(pose_at, s.steps, rose ? &straight : nullptr, false)) return;

  // Last, out of whatever it reached into, the joints go straight to the pose's posture nearest
  // home: the palm-space legs can end with the arm rolled onto its joint limits short of the
  // pose, a posture from which the next program's palm may not reach its target.
  const std::vector<double> posture =
      world.controller().PostureAt(m, s.position, robot.home_palm_yaw_rad);
  if (posture.empty() || palm[2] < s.position[2] - s.joint_below_m) return;
  HandMode joints = open_hand;
  joints.joint_target = posture;
  driver.SetGrasp(joints);
  leg(pose_at, s.joint_steps, &straight, false);
  driver.SetGrasp(open_hand);
}

}  // namespace replan
