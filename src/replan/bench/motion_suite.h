// The motion suite: every step of every task's reference solution, run with the motion
// controller over seeds, each step from the state the previous one left. Records are kept one JSON
// object per line (JSONL) so an interrupted suite loses nothing and can resume.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/bench/solution.h"
#include "replan/bench/task.h"
#include "replan/control/motion_controller.h"

namespace replan {

// One step of a reference solution in one seed.
struct SuiteStepRecord {
  std::string name;          // the step's name in the solution file
  bool run = false;          // false when an earlier step of the chain failed
  bool success = false;      // the motion controller's verdict
  std::string reason;        // MotionReasonName, e.g. "converged", "timeout"
  int control_steps = 0;     // control steps of the program (without the retract)
  double wall_time_s = 0;    // s, retract included
  double sim_time_s = 0;     // s simulated, retract included (0 in records older than it)
  // Per control step of the program, every attempt's in order (empty in older records): the
  // primary term's unweighted cost and the total weighted cost, to 4 significant digits, and
  // how many steps each attempt took (-1: not finite). What a stop rule would have done can be
  // replayed on them.
  std::vector<double> primary_costs;
  std::vector<double> total_costs;
  std::vector<int> attempt_steps;
  // The primary term's unweighted cost once the retract was over (4 significant digits; -1:
  // not recorded): a success the retract undid has it above the success threshold.
  double primary_after_retract = -1;
};

// One (task, seed): the chain of steps and the task's success predicate after the last.
struct SuiteRecord {
  std::string task;
  uint64_t seed = 0;
  std::vector<SuiteStepRecord> steps;
  bool task_success = false;   // the task's predicate after the last step that ran
  double wall_time_s = 0;      // s, the whole chain
  // Every step ran and succeeded, and the task's predicate holds.
  bool chain_success() const;
};

nlohmann::json ToJson(const SuiteRecord& record);
// The record `json` holds, or nullopt when a field is missing or of another type; `error` (when
// given) then names the field.
std::optional<SuiteRecord> ParseSuiteRecord(const nlohmann::json& json,
                                            std::string* error = nullptr);
// As ParseSuiteRecord; throws InputError naming the field instead of returning nullopt.
SuiteRecord SuiteRecordFromJson(const nlohmann::json& json);

// Records in a JSONL file, in file order; a missing file is no records, and an unreadable last
// line (a write cut short) is skipped.
std::vector<SuiteRecord> ReadSuiteRecords(const std::filesystem::path& file);
// Appends one record as one complete line (AppendJsonLine: an incomplete last line left by a
// killed writer is dropped first, so that seed is pending again).
void AppendSuiteRecord(const std::filesystem::path& file, const SuiteRecord& record);
// True when `records` hold (task, seed).
bool HasSuiteRecord(const std::vector<SuiteRecord>& records, const std::string& task,
                    uint64_t seed);

// Seeds first..seeds-1 of `task` that `records` do not hold yet, in order (what --resume runs).
std::vector<uint64_t> PendingSuiteSeeds(const std::vector<SuiteRecord>& records,
                                        const std::string& task, int seeds, int first = 0);

// The records of `task` for seeds first..seeds-1, one per seed in seed order: where a seed was
// recorded more than once (a re-measurement appended to older records), the last one counts.
std::vector<SuiteRecord> LatestSuiteRecords(const std::vector<SuiteRecord>& records,
                                            const std::string& task, int seeds, int first = 0);

// The median of `values` (mean of the middle two for an even count); 0 when empty.
double Median(std::vector<double> values);

// The Markdown results: a table with one row per (task, step) in order of first appearance —
// success rate over the seeds in which the step ran, median control steps and median wall time
// over those runs — then per task the chained end-to-end successes, and the total wall time.
std::string FormatSuiteTable(const std::vector<SuiteRecord>& records);

// Progress of a running suite seed: which step, and the controller's own progress.
struct SuiteProgress {
  const std::string* task = nullptr;
  uint64_t seed = 0;
  int step = 0;  // 0-based
  int num_steps = 0;
  const std::string* step_name = nullptr;
  MotionProgress motion;
};
using SuiteProgressFn = std::function<void(const SuiteProgress&)>;

// Resets a TaskInstance of `task` to `seed` on a fresh World, runs the solution's steps in order
// (placeholders resolved for this seed; the MPC's noise seed is `seed`), stops the chain at the
// first failed step, and evaluates the task's predicate (with a renderer of the World at
// kSuiteRenderWidth x kSuiteRenderHeight when it uses visible()).
SuiteRecord RunSuiteSeed(const Task& task, const Solution& solution, uint64_t seed,
                         MotionSettings settings, const SuiteProgressFn& progress = {});

constexpr int kSuiteRenderWidth = 640;   // px: the perceiver camera's image for visible()
constexpr int kSuiteRenderHeight = 480;  // px

}  // namespace replan
