#include "replan/control/motion_json.h"

#include <fmt/format.h>

namespace replan {

nlohmann::json ToJson(const MotionResult& r) {
  nlohmann::json terms = nlohmann::json::array();
  for (const auto& t : r.terms) {
    terms.push_back({{"label", t.label}, {"primary", t.primary}, {"start_cost", t.start_cost},
                     {"end_cost", t.end_cost}});
  }
  return {{"success", r.success},
          {"reason", MotionReasonName(r.reason)},
          {"detail", r.detail},
          {"attempts", r.attempts},
          {"control_steps", r.control_steps},
          {"sim_time_s", r.sim_time_s},
          {"wall_time_s", r.wall_time_s},
          {"terms", terms},
          {"touched", r.touched},
          {"max_speed_ratio", r.max_speed_ratio},
          {"rollout_steps", r.rollout_steps}};
}

std::string Summary(const MotionResult& r) {
  std::string out = fmt::format(
      "{} ({}) after {} control steps, {:.2f} s simulated, {:.2f} s wall, {} attempt(s)\n",
      r.success ? "success" : "failure", MotionReasonName(r.reason), r.control_steps, r.sim_time_s,
      r.wall_time_s, r.attempts);
  if (!r.detail.empty()) out += r.detail + (r.detail.back() == '\n' ? "" : "\n");
  for (const auto& t : r.terms) {
    out += fmt::format("  {:<60} {:>8.4f} -> {:>8.4f}{}\n", t.label, t.start_cost, t.end_cost,
                       t.primary ? "  (primary)" : "");
  }
  out += fmt::format("  touched: {}\n", r.touched.empty() ? "nothing" : fmt::format("{}", fmt::join(r.touched, ", ")));
  out += fmt::format("  peak joint speed: {:.0f} % of the limit\n", 100 * r.max_speed_ratio);
  return out;
}

}  // namespace replan
