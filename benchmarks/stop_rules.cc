// Replays stop rules on recorded motions: what a stricter rule for stopping an attempt that makes
// no progress (StopRule) would have done to the steps of a motion-suite run, without running
// them again. The records keep every control step's primary and total cost (motion-suite
// records, or motion_settings records, written since they do); the rule is the controller's own
// ProgressMonitor, fed the same costs in the same order.
//
//   ./build/stop_rules --records docs/results/motion-suite.jsonl
//       --rule min_steps=200,improvement_window=150
//       --rule min_steps=150,improvement_window=100,min_total_improvement=0.01
//
// For each rule: the successes it keeps (replayed exactly: the first attempt, or a later one after
// attempts the rule ends at the same step), the successes it would cut short, the successes whose
// earlier attempt it would end sooner (from then on the World would differ: not known), and the
// control steps of the failed motions, recorded against replayed (an attempt after one the rule
// ends sooner is replayed on its recorded costs, an estimate). Only rules stricter than the one the
// records were made with can be replayed: where a rule would let an attempt run past its recorded
// end, that motion counts as not known.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/bench/motion_suite.h"
#include "replan/common/error.h"
#include "replan/common/jsonl.h"
#include "replan/common/strings.h"
#include "replan/control/motion_controller.h"
#include "replan/control/motion_settings_text.h"
#include "replan/control/stop_rule.h"

namespace {

struct Motion {
  std::string task, name;
  uint64_t seed = 0;
  replan::SuiteStepRecord step;
};

// Every step that ran and kept its per-step costs, from suite records or motion_settings records.
std::vector<Motion> ReadMotions(const std::vector<std::string>& files, int* without_costs) {
  std::vector<Motion> motions;
  for (const auto& file : files) {
    if (!std::filesystem::exists(file)) throw replan::InputError("no records file '" + file + "'");
    replan::ForEachJsonLine(file, [&](const nlohmann::json& j, int) {
      const nlohmann::json& record = j.is_object() && j.contains("record") ? j.at("record") : j;
      auto r = replan::ParseSuiteRecord(record);
      if (!r) return;
      for (const auto& s : r->steps) {
        if (!s.run) continue;
        size_t total = 0;
        for (int n : s.attempt_steps) total += static_cast<size_t>(n);
        if (s.attempt_steps.empty() || total != s.primary_costs.size() ||
            total != s.total_costs.size()) {
          ++*without_costs;
          continue;
        }
        motions.push_back({r->task, s.name, r->seed, s});
      }
    });
  }
  return motions;
}

// What a rule does to one recorded motion.
struct Replay {
  enum class Outcome { kKept, kCut, kUnknown, kFailed } outcome = Outcome::kKept;
  int recorded_steps = 0;
  int replayed_steps = 0;  // the control steps the rule would have run (after an attempt it ends
                           // sooner, an estimate from the recorded costs)
};

// The control steps after which `rule` ends an attempt with these costs, or -1 when it does not.
int StopsAfter(const replan::StopRule& rule, const double* primary, const double* total, int n) {
  replan::ProgressMonitor monitor(rule);
  for (int i = 0; i < n; ++i) {
    if (monitor.Add(primary[i], total[i])) return i + 1;
  }
  return -1;
}

// `recorded` is the rule the records were made with.
Replay ReplayMotion(const replan::SuiteStepRecord& s, const replan::StopRule& rule,
                    const replan::StopRule& recorded) {
  Replay out;
  size_t offset = 0;
  bool changed = false;  // an earlier attempt ended sooner: later ones are estimates
  for (size_t a = 0; a < s.attempt_steps.size(); ++a) {
    const int n = s.attempt_steps[a];
    const double* primary = s.primary_costs.data() + offset;
    const double* total = s.total_costs.data() + offset;
    offset += static_cast<size_t>(n);
    out.recorded_steps += n;
    if (a + 1 == s.attempt_steps.size() && s.success) {
      // The controller judges success before progress: the step that succeeded is not fed.
      const int stop = StopsAfter(rule, primary, total, n - 1);
      out.outcome = changed ? Replay::Outcome::kUnknown
                            : (stop >= 0 ? Replay::Outcome::kCut : Replay::Outcome::kKept);
      out.replayed_steps += stop >= 0 ? stop : n;
      return out;
    }
    int stop = StopsAfter(rule, primary, total, n);
    if (stop < 0) {
      // Ended by the recorded rule, the rule given would have let it run on past the record;
      // else it ended by its step cap or the program's duration, which this rule does not change.
      if (StopsAfter(recorded, primary, total, n) == n) {
        out.outcome = Replay::Outcome::kUnknown;
        out.replayed_steps += n;
        return out;
      }
      stop = n;
    }
    out.replayed_steps += stop;
    if (stop < n) changed = true;
  }
  out.outcome = s.success ? Replay::Outcome::kKept : Replay::Outcome::kFailed;
  return out;
}

replan::StopRule ParseRule(const std::string& text) {
  replan::MotionSettings settings;
  static const std::vector<std::string> kKeys = [] {
    std::vector<std::string> keys;
    for (const auto& key : replan::MotionSettingKeys()) {
      if (key.stop_rule) keys.push_back(key.name);
    }
    return keys;
  }();
  for (const std::string& part : replan::SplitCommaList(text)) {
    const std::string key = part.substr(0, part.find('='));
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      throw replan::InputError(fmt::format("--rule '{}': '{}' is not a stop setting; use {}", text,
                                           key, fmt::join(kKeys, ", ")));
    }
    replan::ApplyMotionSetting(settings, part);
  }
  return settings.stop;
}

std::string Describe(const replan::StopRule& r) {
  return fmt::format("min_steps={} window={} min_improvement={:g} min_total_improvement={:g}",
                     r.min_steps, r.window, r.min_improvement, r.min_total_improvement);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Replays stop rules on recorded motions"};
  std::vector<std::string> records, rules;
  bool list = false;
  app.add_option("--records", records, "motion-suite or motion_settings records (.jsonl)")->required();
  app.add_option("--rule", rules,
                 "comma-separated stop settings (min_steps, improvement_window, min_improvement, "
                 "min_total_improvement); repeatable; the controller's defaults first always");
  app.add_flag("--list", list, "also list every success a rule cuts short or changes");
  CLI11_PARSE(app, argc, argv);
  try {
    int without_costs = 0;
    const std::vector<Motion> motions = ReadMotions(records, &without_costs);
    std::printf("%zu recorded motions with per-step costs", motions.size());
    if (without_costs) std::printf(" (%d more without them, left out)", without_costs);
    std::printf("\n\n");
    std::vector<replan::StopRule> parsed = {replan::StopRule{}};
    for (const auto& r : rules) parsed.push_back(ParseRule(r));
    std::printf("| rule | successes kept | cut short | not known | failed motions | their control "
                "steps, recorded → replayed |\n|---|---|---|---|---|---|\n");
    std::vector<std::string> listed;
    for (const auto& rule : parsed) {
      int kept = 0, cut = 0, unknown = 0, failed = 0;
      long failed_recorded = 0, failed_replayed = 0;
      for (const Motion& m : motions) {
        const Replay r = ReplayMotion(m.step, rule, replan::StopRule{});
        switch (r.outcome) {
          case Replay::Outcome::kKept: ++kept; break;
          case Replay::Outcome::kCut: ++cut; break;
          case Replay::Outcome::kUnknown: ++unknown; break;
          case Replay::Outcome::kFailed:
            ++failed;
            failed_recorded += r.recorded_steps;
            failed_replayed += r.replayed_steps;
            break;
        }
        if (list && (r.outcome == Replay::Outcome::kCut ||
                     (r.outcome == Replay::Outcome::kUnknown && m.step.success))) {
          listed.push_back(fmt::format("{}: {} seed {} '{}': {} after {} control steps (stopped at {})",
                                       Describe(rule), m.task, m.seed, m.name,
                                       r.outcome == Replay::Outcome::kCut ? "cut" : "not known",
                                       r.recorded_steps, r.replayed_steps));
        }
      }
      std::printf("| %s | %d | %d | %d | %d | %ld → %ld |\n", Describe(rule).c_str(), kept, cut,
                  unknown, failed, failed_recorded, failed_replayed);
    }
    for (const auto& line : listed) std::printf("%s\n", line.c_str());
  } catch (const replan::InputError& e) {
    std::fprintf(stderr, "stop_rules: %s\n", e.what());
    return 2;
  }
  return 0;
}
