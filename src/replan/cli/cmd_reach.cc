// `replan reach`: whether the arm can hold each handle of a scene at every position its door or
// drawer declares, and reach each part with a declared way in the way a carried object goes in,
// from the kinematics alone.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "replan/cli/commands.h"
#include "replan/control/carry/carry.h"
#include "replan/sim/arm_controller.h"
#include "replan/sim/reach_check.h"
#include "replan/sim/scene.h"

namespace {

struct ReachOptions {
  std::vector<std::string> scenes;  // empty: every scene package found
  int samples = 11;
};

// The fractions held from closed on, e.g. "0-0.60", or "none".
std::string HeldText(const replan::HandleReach& r) {
  if (r.held_to_fraction < 0) return "none";
  return fmt::format("0-{:.2f}", r.held_to_fraction);
}

int Run(const ReachOptions& opts) {
  const std::vector<std::string> names =
      opts.scenes.empty() ? replan::Scene::PackageNames() : opts.scenes;
  // Each scene loaded once, for both tables.
  std::vector<std::unique_ptr<replan::Scene>> scenes;
  for (const std::string& name : names) scenes.push_back(replan::Scene::Load(name));
  int short_handles = 0;
  fmt::print("{:<14} {:<30} {:<30} {:>7} {:>7}  {:<10} {}\n", "scene", "handle", "articulation",
             "closed", "open", "held", "at the first position not held");
  for (const auto& scene : scenes) {
    const replan::ArmController arm(scene->model(), scene->robot());
    for (const replan::HandleReach& r :
         replan::CheckHandleReach(*scene, arm, opts.samples)) {
      std::string miss = "-";
      for (const auto& s : r.samples) {
        if (s.reach.reached) continue;
        miss = fmt::format("fraction {:.2f} ({:.3f}): palm {:.3f} m, {:.2f} rad off", s.fraction,
                           s.joint_value, s.reach.position_error_m, s.reach.turn_error_rad);
        break;
      }
      if (!r.held_throughout()) ++short_handles;
      fmt::print("{:<14} {:<30} {:<30} {:>7.3f} {:>7.3f}  {:<10} {}\n", scene->name(), r.part,
                 r.articulation, r.closed, r.open, HeldText(r), miss);
    }
  }
  if (short_handles > 0) {
    fmt::print("{} handle(s) cannot be held all the way from closed to open: a program asking "
               "for the positions past 'held' cannot succeed by pulling the handle\n",
               short_handles);
  }

  // Parts entered through a way in: the palm at the part's site, as a carry holds an object
  // going in (from the side, tilted down by one of the carry's pitches; or from above).
  const replan::CarryShapingSettings carry;
  const std::vector<double> pitches = replan::SidePitches(carry);
  int short_entries = 0;
  fmt::print("\n{:<14} {:<30} {:<28} {:<8} {}\n", "scene", "part entered", "held", "reached",
             "palm off by");
  for (const auto& scene : scenes) {
    const replan::ArmController arm(scene->model(), scene->robot());
    for (const replan::EntryReach& e :
         replan::CheckEntryReach(*scene, arm, carry.side_headroom_m, pitches)) {
      const std::string held =
          e.from_side ? fmt::format("side, yaw {:+.2f} pitch {:.2f}", e.yaw_rad, e.pitch_rad)
                      : fmt::format("above, yaw {:+.2f}", e.yaw_rad);
      if (!e.reach.reached) ++short_entries;
      fmt::print("{:<14} {:<30} {:<28} {:<8} {:.3f} m, {:.2f} rad\n", scene->name(), e.part,
                 held, e.reach.reached ? "yes" : "no", e.reach.position_error_m,
                 e.reach.turn_error_rad);
    }
  }
  if (short_entries > 0) {
    fmt::print("{} part(s) entered through a way in are out of the hand's reach held that way: "
               "an object carried there stops short\n",
               short_entries);
  }
  return short_handles == 0 && short_entries == 0 ? 0 : 1;
}

}  // namespace

REPLAN_COMMAND(Reach) {
  auto opts = std::make_shared<ReachOptions>();
  auto* sub = app.add_subcommand(
      "reach", "Check that the arm can hold each handle at every position its articulation "
               "declares, and reach each part entered through a way in (exit status 1 when one "
               "cannot)");
  sub->add_option("--scene", opts->scenes,
                  "scene package name or path (repeatable; default: every package found)");
  sub->add_option("--samples", opts->samples, "positions checked from closed to open")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  return [opts]() -> int { return Run(*opts); };
}
