#include "replan/control/motion_settings_text.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>

#include "replan/common/error.h"

namespace replan {
namespace {

// One key: a reference to the field it sets, read back for descriptions.
struct Field {
  MotionSettingKey key;
  double lo, hi;
  bool integer;
  std::function<double&(MotionSettings&)> real;  // for double fields
  std::function<int&(MotionSettings&)> whole;    // for int fields
  std::function<bool&(MotionSettings&)> flag;    // for bool fields (0 or 1)
};

Field Real(std::string name, std::string help, double lo, double hi,
           std::function<double&(MotionSettings&)> f) {
  return {{std::move(name), std::move(help)}, lo, hi, false, std::move(f), {}, {}};
}
Field Whole(std::string name, std::string help, double lo, double hi,
            std::function<int&(MotionSettings&)> f) {
  return {{std::move(name), std::move(help)}, lo, hi, true, {}, std::move(f), {}};
}
Field Flag(std::string name, std::string help, std::function<bool&(MotionSettings&)> f) {
  return {{std::move(name), std::move(help)}, 0, 1, true, {}, {}, std::move(f)};
}

const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
      Whole("rollouts", "rollouts per planning iteration, nominal included (1-1000)", 1, 1000,
            [](MotionSettings& s) -> int& { return s.sampling.num_rollouts; }),
      Real("horizon_s", "s: length of each rollout (0.05-5)", 0.05, 5,
           [](MotionSettings& s) -> double& { return s.sampling.horizon_s; }),
      Whole("knots", "spline knots over the horizon (2-50)", 2, 50,
            [](MotionSettings& s) -> int& { return s.sampling.num_knots; }),
      Real("noise_scale", "sampling noise, a fraction of each action's range (0.001-1)", 0.001, 1,
           [](MotionSettings& s) -> double& { return s.sampling.noise_scale; }),
      Real("smoothness_weight", "cost per squared knot-to-knot change (0-100)", 0, 100,
           [](MotionSettings& s) -> double& { return s.sampling.smoothness_weight; }),
      Real("rollout_timestep_s", "s: physics step inside rollouts (0.0005-0.05)", 0.0005, 0.05,
           [](MotionSettings& s) -> double& { return s.sampling.rollout_timestep_s; }),
      Whole("solver_iterations", "constraint-solver iterations inside rollouts (0: the scene's; 0-1000)",
            0, 1000, [](MotionSettings& s) -> int& { return s.sampling.rollout_solver_iterations; }),
      Real("solver_tolerance", "constraint-solver tolerance inside rollouts (0: the scene's; 0-1)", 0, 1,
           [](MotionSettings& s) -> double& { return s.sampling.rollout_solver_tolerance; }),
      Flag("freeze_resting_objects", "objects at rest out of reach of what moves are frozen in the "
           "rollouts until something comes near (0 or 1)",
           [](MotionSettings& s) -> bool& { return s.sampling.freeze_resting_objects; }),
      Real("freeze_margin_m", "m: a frozen object thaws once a moving body's bounding sphere is "
           "this near (0-1)", 0, 1,
           [](MotionSettings& s) -> double& { return s.sampling.resting.margin_m; }),
      Flag("prune_rollouts", "abandon a rollout once it costs more than a finished one; the same "
           "policy is chosen (0 or 1)", [](MotionSettings& s) -> bool& { return s.sampling.prune_rollouts; }),
      Whole("threads", "rollout threads, the caller included (1-64)", 1, 64,
            [](MotionSettings& s) -> int& { return s.sampling.num_threads; }),
      Whole("physics_steps_per_control", "World physics steps per control step (1-100)", 1, 100,
            [](MotionSettings& s) -> int& { return s.physics_steps_per_control; }),
      Whole("plan_every", "lock-step: control steps per planning iteration, the World acting on "
            "the last policy in between (1-20)", 1, 20,
            [](MotionSettings& s) -> int& { return s.plan_every; }),
      Whole("warmup_steps", "control steps before success may be declared (0-10000)", 0, 10000,
            [](MotionSettings& s) -> int& { return s.warmup_steps; }),
      Real("success_cost", "primary cost at or under which a motion succeeds (0-10)", 0, 10,
           [](MotionSettings& s) -> double& { return s.success_cost; }),
      Whole("min_steps", "control steps before an attempt may stop for lack of progress (0-100000)",
            0, 100000, [](MotionSettings& s) -> int& { return s.stop.min_steps; }),
      Whole("improvement_window", "control steps over which progress is judged (1-100000)", 1,
            100000, [](MotionSettings& s) -> int& { return s.stop.window; }),
      Real("min_improvement", "least fall of the best primary cost over the window that counts as "
           "progress (0-10)", 0, 10, [](MotionSettings& s) -> double& { return s.stop.min_improvement; }),
      Real("min_total_improvement", "... or of the best total cost (0: not looked at; 0-100)", 0,
           100, [](MotionSettings& s) -> double& { return s.stop.min_total_improvement; }),
      Whole("max_steps_per_attempt", "hard cap on control steps per attempt (1-100000)", 1, 100000,
            [](MotionSettings& s) -> int& { return s.max_steps_per_attempt; }),
      Whole("max_attempts", "attempts, each from the state the previous left (1-100)", 1, 100,
            [](MotionSettings& s) -> int& { return s.max_attempts; }),
      Flag("retract", "retract to a camera-clear pose afterwards (0 or 1)",
           [](MotionSettings& s) -> bool& { return s.retract.enabled; }),
      Flag("success_after_retract", "a program that stalled or ran out of steps succeeds when "
           "its primary about the scene is met once the retract is over (0 or 1)",
           [](MotionSettings& s) -> bool& { return s.success_after_retract; }),
      Real("retract_hold_tolerance", "how much of a held primary about the scene (rad, m) a "
           "tracked retract leg may undo before it is planned instead (0-10)", 0, 10,
           [](MotionSettings& s) -> double& { return s.retract.hold_tolerance; }),
      Whole("retract_rollouts", "rollouts per planning iteration while retracting (0: as the "
            "program's; 0-1000)", 0, 1000, [](MotionSettings& s) -> int& { return s.retract.rollouts; }),
      Flag("realtime", "plan on a thread of its own while the World keeps the wall clock's rate "
           "(0 or 1)", [](MotionSettings& s) -> bool& { return s.realtime; }),
      Flag("carry_shaping", "stage programs that carry an object: reach, grasp, carry (0 or 1)",
           [](MotionSettings& s) -> bool& { return s.carry_shaping; }),
      Real("carry_grasp_distance_m", "m: the gripper closes once the palm is this close to its "
           "target (0.001-0.05)", 0.001, 0.05,
           [](MotionSettings& s) -> double& { return s.carry.grasp_distance_m; }),
      Real("carry_grip_squeeze_m", "m: a box grasped by its body is gripped to its width less "
           "this (0-0.05)", 0, 0.05,
           [](MotionSettings& s) -> double& { return s.carry.grip_squeeze_m; }),
      Real("carry_lift_weight", "weight of the lift term of an object taken away (0-100)", 0, 100,
           [](MotionSettings& s) -> double& { return s.carry.lift_weight; }),
      Real("carry_clearance_m", "m: a carried object stays this far above its target until near "
           "it (0-0.5)", 0, 0.5,
           [](MotionSettings& s) -> double& { return s.shaping.clearance_m; }),
      Real("carry_clearance_near_m", "m: ... fully let down this near it horizontally (0-1)", 0, 1,
           [](MotionSettings& s) -> double& { return s.shaping.clearance_near_m; }),
      Real("carry_clearance_far_m", "m: ... held up from this far off horizontally (0-1)", 0, 1,
           [](MotionSettings& s) -> double& { return s.shaping.clearance_far_m; }),
      Real("carry_stack_clearance_m", "m: an object stacked on another clears its top by this "
           "until over it (0-0.3)", 0, 0.3,
           [](MotionSettings& s) -> double& { return s.shaping.stack_clearance_m; }),
      Real("carry_lift_m", "m: an object taken away, grasped from above, travels this far above "
           "its start (0-0.5)", 0, 0.5,
           [](MotionSettings& s) -> double& { return s.shaping.lift_m; }),
      Real("carry_entry_through_m", "m: an object this near its target along a declared way in is "
           "through the opening (0-0.5)", 0, 0.5,
           [](MotionSettings& s) -> double& { return s.shaping.entry_through_m; }),
      Real("carry_reach_clearance_m", "m: the open fingertips clear a box reached from above by "
           "this until over it (0-0.3)", 0, 0.3,
           [](MotionSettings& s) -> double& { return s.shaping.reach_clearance_m; }),
      Real("carry_reach_near_m", "m: ... fully let down this near it horizontally (0-0.5)", 0, 0.5,
           [](MotionSettings& s) -> double& { return s.shaping.reach_near_m; }),
      Real("carry_reach_far_m", "m: ... held up from this far off horizontally (0-0.5)", 0, 0.5,
           [](MotionSettings& s) -> double& { return s.shaping.reach_far_m; }),
      Real("carry_walled_room_m", "m: a box with less room than this beside both pairs of its "
           "faces stands between walls (0-0.5)", 0, 0.5,
           [](MotionSettings& s) -> double& { return s.shaping.walled_room_m; }),
      Real("carry_reach_along_near_m", "m: between walls, along the fingers' width, fully let "
           "down this near a box (0-0.5)", 0, 0.5,
           [](MotionSettings& s) -> double& { return s.shaping.reach_along_near_m; }),
      Real("carry_reach_along_far_m", "m: ... held up from this far off (0-0.5)", 0, 0.5,
           [](MotionSettings& s) -> double& { return s.shaping.reach_along_far_m; }),
      Real("carry_grip_depth_m", "m: between walls the fingers close once the pads reach this far "
           "down a box's faces (0-0.1)", 0, 0.1,
           [](MotionSettings& s) -> double& { return s.shaping.grip_depth_m; }),
      Real("carry_descend_within_fraction", "the open hand comes down on a box within this "
           "fraction of the fingers' clearance of its faces (0-1)", 0, 1,
           [](MotionSettings& s) -> double& { return s.shaping.descend_within_fraction; }),
      Real("carry_descend_slope", "m/m: on open ground the open hand's floor rises this much per "
           "metre off a box's middle (0: a step; 0-100)", 0, 100,
           [](MotionSettings& s) -> double& { return s.shaping.descend_slope; }),
      Real("carry_frame_standoff_m", "m: the open palm waits this far behind a side grasp frame "
           "while it turns to it (0-0.3)", 0, 0.3,
           [](MotionSettings& s) -> double& { return s.shaping.frame_standoff_m; }),
      Real("carry_side_headroom_m", "m: a carry to a target with a horizontal way in and less "
           "room than this above it holds the object from the side (0: never; 0-2)", 0, 2,
           [](MotionSettings& s) -> double& { return s.shaping.side_headroom_m; }),
      Real("carry_side_pitch_rad", "rad: ... the approach axis tilted down by at least this "
           "(0-1.2)", 0, 1.2,
           [](MotionSettings& s) -> double& { return s.shaping.side_pitch_rad; }),
      Real("carry_side_pitch_max_rad", "rad: ... or up to this, the pitch whose postures leave "
           "the joints most room (at most carry_side_pitch_rad: fixed; 0-1.2)", 0, 1.2,
           [](MotionSettings& s) -> double& { return s.shaping.side_pitch_max_rad; }),
      Whole("carry_side_pitch_choices", "pitches tried from carry_side_pitch_rad to "
            "carry_side_pitch_max_rad (1-20)", 1, 20,
            [](MotionSettings& s) -> int& { return s.shaping.side_pitch_choices; }),
      Real("carry_entry_lined_up_m", "m: held from the side, an object goes into its target's "
           "opening only within this of the way in (0: no such gate; 0-0.2)", 0, 0.2,
           [](MotionSettings& s) -> double& { return s.shaping.entry_lined_up_m; }),
      Real("carry_rim_clearance_m", "m: into a part entered from above, the object's bottom "
           "stays this far above the target object's top until over the opening (negative: "
           "no rim rule; -1-0.3)", -1, 0.3,
           [](MotionSettings& s) -> double& { return s.shaping.rim_clearance_m; }),
      Real("carry_entry_gate_weight", "weight of the entry gate of an object held from the "
           "side (0-100)", 0, 100,
           [](MotionSettings& s) -> double& { return s.carry.entry_gate_weight; }),
      Real("carry_entry_gate_margin_m", "m: ... until then it stays this far beyond its half "
           "size in front of the target's box (0-0.3)", 0, 0.3,
           [](MotionSettings& s) -> double& { return s.shaping.entry_gate_margin_m; }),
      Real("retract_back_off_max_m", "m: a hand held from the side backs off up to this far "
           "while something low stands above it (0-1)", 0, 1,
           [](MotionSettings& s) -> double& { return s.retract.back_off_max_m; }),
      Real("carry_room_difference_m", "m: the fingers close on the roomier pair of a box's faces "
           "when the room differs by more than this (0-0.1)", 0, 0.1,
           [](MotionSettings& s) -> double& { return s.shaping.room_difference_m; }),
  };
  return fields;
}

double Value(const Field& f, MotionSettings& s) {
  if (f.real) return f.real(s);
  if (f.whole) return f.whole(s);
  return f.flag(s) ? 1 : 0;
}

std::string Format(const Field& f, double v) {
  return f.integer ? fmt::format("{}", static_cast<long>(v)) : fmt::format("{:g}", v);
}

std::string KeyList() {
  std::string out;
  for (const Field& f : Fields()) out += (out.empty() ? "" : ", ") + f.key.name;
  return out;
}

}  // namespace

const std::vector<MotionSettingKey>& MotionSettingKeys() {
  static const std::vector<MotionSettingKey> keys = [] {
    std::vector<MotionSettingKey> out;
    MotionSettings s;
    const char* stop_begin = reinterpret_cast<const char*>(&s.stop);
    const char* stop_end = stop_begin + sizeof(s.stop);
    for (const Field& f : Fields()) {
      out.push_back(f.key);
      const char* at = f.real    ? reinterpret_cast<const char*>(&f.real(s))
                       : f.whole ? reinterpret_cast<const char*>(&f.whole(s))
                                 : reinterpret_cast<const char*>(&f.flag(s));
      out.back().stop_rule = at >= stop_begin && at < stop_end;
    }
    return out;
  }();
  return keys;
}

void ApplyMotionSetting(MotionSettings& settings, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(fmt::format("motion setting '{}': write key=value; keys: {}", assignment,
                                 KeyList()));
  }
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  const Field* field = nullptr;
  for (const Field& f : Fields()) {
    if (f.key.name == key) field = &f;
  }
  if (!field) {
    throw InputError(fmt::format("motion setting '{}': unknown key; keys: {}", key, KeyList()));
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const bool parsed = !text.empty() && end && *end == '\0' && errno == 0 && std::isfinite(v);
  if (!parsed || v < field->lo || v > field->hi || (field->integer && v != std::floor(v))) {
    throw InputError(fmt::format("motion setting {}: '{}' is not {} in [{}, {}] ({})", key, text,
                                 field->integer ? "a whole number" : "a number",
                                 Format(*field, field->lo), Format(*field, field->hi),
                                 field->key.help));
  }
  if (field->real) field->real(settings) = v;
  if (field->whole) field->whole(settings) = static_cast<int>(v);
  if (field->flag) field->flag(settings) = v != 0;
}

std::string DescribeMotionSettings(const MotionSettings& settings) {
  MotionSettings s = settings;
  std::string out;
  for (const Field& f : Fields()) {
    out += (out.empty() ? "" : " ") + f.key.name + "=" + Format(f, Value(f, s));
  }
  return out;
}

std::string DescribeMotionSettingChanges(const MotionSettings& settings,
                                         const MotionSettings& base) {
  MotionSettings s = settings, b = base;
  std::string out;
  for (const Field& f : Fields()) {
    if (Value(f, s) == Value(f, b)) continue;
    out += (out.empty() ? "" : " ") + f.key.name + "=" + Format(f, Value(f, s));
  }
  return out.empty() ? "defaults" : out;
}

}  // namespace replan
