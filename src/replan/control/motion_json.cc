#include "replan/control/motion_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "replan/sim/frames.h"

namespace replan {

nlohmann::json ToJson(const MotionResult& r) {
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& t : r.terms) {
    terms.push_back({{"label", t.label}, {"primary", t.primary}, {"start_cost", t.start_cost},
                     {"end_cost", t.end_cost}, {"after_retract_cost", t.after_retract_cost}});
  }
  // [t, primary, total] triples, rounded: a plot needs no more digits.
  nlohmann::json curve = nlohmann::json::array();
  auto round = [](double v) { return std::round(v * 1e4) / 1e4; };
  for (const auto& c : r.cost_curve) curve.push_back({round(c.t), round(c.primary), round(c.total)});
  nlohmann::json out = {{"success", r.success},
          {"reason", MotionReasonName(r.reason)},
          {"detail", r.detail},
          {"attempts", r.attempts},
          {"retracted", r.retracted},
          {"held_after_retract", r.held_after_retract},
          {"met_by_retract", r.met_by_retract},
          {"control_steps", r.control_steps},
          {"sim_time_s", r.sim_time_s},
          {"total_sim_time_s", r.total_sim_time_s},
          {"wall_time_s", r.wall_time_s},
          {"terms", terms},
          {"touched", r.touched},
          {"max_speed_ratio", r.max_speed_ratio},
          {"rollout_steps", r.planner.rollout_steps},
          {"rollouts", r.planner.rollouts},
          {"pruned_rollouts", r.planner.pruned_rollouts},
          {"rollout_solver_iterations", r.planner.solver_iterations},
          {"rollout_contacts", r.planner.contacts},
          {"cost_curve", curve}};
  if (r.realtime) {
    const RealtimeStats& rt = r.realtime_stats;
    out["realtime"] = {{"plan_iterations", rt.plan_iterations},
                       {"control_steps", rt.control_steps},
                       {"mean_plan_age_s", rt.mean_plan_age_s},
                       {"max_plan_age_s", rt.max_plan_age_s},
                       {"max_behind_s", rt.max_behind_s},
                       {"late_steps", rt.late_steps}};
  }
  return out;
}

std::string Summary(const MotionResult& r) {
  std::string out = fmt::format(
      "{} ({}) after {} control steps, {:.2f} s simulated, {:.2f} s wall, {} attempt(s); "
      "{:.2f}x real time with the retract\n",
      r.success ? "success" : "failure", MotionReasonName(r.reason), r.control_steps, r.sim_time_s,
      r.wall_time_s, r.attempts, r.wall_time_s > 0 ? r.total_sim_time_s / r.wall_time_s : 0.0);
  if (!r.detail.empty()) out += r.detail + (r.detail.back() == '\n' ? "" : "\n");
  for (const auto& t : r.terms) {
    out += fmt::format("  {:<60} {:>8.4f} -> {:>8.4f}", t.label, t.start_cost, t.end_cost);
    if (r.retracted) out += fmt::format(" -> {:>8.4f} after the retract", t.after_retract_cost);
    out += t.primary ? "  (primary)\n" : "\n";
  }
  if (r.undone_by_retract()) {
    out += "  the retract undid the success: the primary term is no longer within its threshold\n";
  }
  out += fmt::format("  touched: {}\n", r.touched.empty() ? "nothing" : fmt::format("{}", fmt::join(r.touched, ", ")));
  out += fmt::format("  peak joint speed: {:.0f} % of the limit\n", 100 * r.max_speed_ratio);
  if (r.realtime) {
    const RealtimeStats& rt = r.realtime_stats;
    out += fmt::format(
        "  real time: {} plans for {} control steps; plans were {:.0f} ms old on average, {:.0f} ms "
        "at most; the World fell {:.0f} ms behind the clock at most ({} late steps)\n",
        rt.plan_iterations, rt.control_steps, 1e3 * rt.mean_plan_age_s, 1e3 * rt.max_plan_age_s,
        1e3 * rt.max_behind_s, rt.late_steps);
  }
  return out;
}

nlohmann::json MotionTraceLine(const World& w, size_t program, int step) {
  const mjData* d = w.data();
  const Robot& robot = w.scene().robot();
  const Action& a = w.last_action();
  const Action now = w.controller().CurrentAction(d);
  nlohmann::json line = {{"program", program},
                         {"step", step},
                         {"time", d->time},
                         {"target", std::vector<double>(a.begin(), a.end())},
                         {"palm", std::vector<double>(now.begin(), now.end())},
                         {"gripper_command", w.controller().grasp().gripper}};
  std::vector<double> joints;
  for (int j = 0; j < kArmDof; ++j) {
    const double q = d->qpos[robot.qpos_adr[j]];
    joints.push_back((q - robot.q_min[j]) / (robot.q_max[j] - robot.q_min[j]));
  }
  line["joint_fraction"] = joints;
  nlohmann::json objects = nlohmann::json::object();
  const auto& all = w.scene().objects();
  for (size_t i = 0; i < all.size(); ++i) {
    if (!all[i].movable) continue;
    const mjtNum* p = d->xpos + 3 * all[i].body_id;
    const mjtNum* r = d->xmat + 9 * all[i].body_id;
    objects[all[i].name] = {{"pos", {p[0], p[1], p[2]}},
                            {"yaw", FloorYaw(r)},
                            {"tilt", std::acos(std::clamp(r[8], -1.0, 1.0))},  // body z from up
                            {"held", w.Holding(static_cast<int>(i))}};
  }
  line["objects"] = objects;
  nlohmann::json articulations = nlohmann::json::object();
  for (const auto& o : all) {
    for (const auto& a : o.articulations) articulations[a.name] = d->qpos[a.qpos_adr];
  }
  line["articulations"] = articulations;
  return line;
}

}  // namespace replan
