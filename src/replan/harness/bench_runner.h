// The benchmark grid: every (task, method, seed) cell of a run of the agent, each in its own
// `replan run` process (a crash or a hang loses only that cell; a wall-clock limit per cell
// turns a hang into a recorded timeout), recorded as one JSON line per finished cell that is
// written whole and fsynced, so that running the same command again resumes: finished cells
// are skipped, interrupted ones run again, none is recorded twice.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace replan {

struct BenchCell {
  std::string task;    // id or task file
  std::string method;  // replan, no-verifier, ...
  uint64_t seed = 0;
  // "<task>-<method>-s<seed>", e.g. "buried_cube-replan-s0" (the task file's stem).
  std::string Name() const;
};

struct BenchSettings {
  std::vector<std::string> tasks;           // ids or task files
  std::vector<std::string> methods = {"replan"};
  int seeds = 10;                           // seeds first_seed .. seeds-1
  int first_seed = 0;
  std::string llm = "offline";              // --llm of every cell
  int jobs = 1;                             // cells at once (one process each)
  int threads = 1;                          // MPC threads per cell
  int shard = 0, shards = 1;                // this process runs cells i with i % shards == shard
  double cell_timeout_s = 3600;             // wall-clock limit per cell
  std::vector<std::string> run_args;        // more `replan run` options, the same for every cell
  std::filesystem::path out;                // results folder
  std::string binary;                       // the replan executable to run cells with
};

// This shard's cells, in order: task-major, then method, then seed.
std::vector<BenchCell> BenchCells(const BenchSettings& settings);
// What a resumed run must share with the first: tasks, methods, seeds, llm, threads, run
// arguments and the source commit (not jobs or the shard).
nlohmann::json BenchConfig(const BenchSettings& settings);
// Creates <out>/config.json holding BenchConfig(settings) if there is none (atomically: readers
// and concurrent shards see a whole file or none); else throws InputError saying what differs
// from the configuration there.
void WriteBenchConfig(const BenchSettings& settings);
// The records file of this shard: records.jsonl, or records-<i>of<n>.jsonl when sharded.
std::filesystem::path RecordsFile(const BenchSettings& settings);

// Every record of every records*.jsonl in `dir`; a line that is not whole JSON (a write cut by
// a kill) is skipped.
std::vector<nlohmann::json> ReadBenchRecords(const std::filesystem::path& dir);
// Appends `record` as one complete line (AppendJsonLine: one write, fsync, an incomplete last
// line left by a killed writer dropped first); throws std::runtime_error naming the file.
void AppendBenchRecord(const std::filesystem::path& file, const nlohmann::json& record);
// The record of a finished cell, read from its run folder's trace: success by the task's
// predicate, the agent's verdict, stop reason, counts and times. `exit_code` and `timed_out`
// describe how its process ended.
nlohmann::json CellRecord(const BenchCell& cell, const std::filesystem::path& run_dir,
                          int exit_code, bool timed_out, double wall_s);

struct BenchProgress {
  int total = 0;     // this shard's cells
  int skipped = 0;   // recorded before this run started
  int done = 0;      // recorded by this run
  int running = 0;
  int failed = 0;    // done cells whose task did not succeed
  double eta_s = 0;  // from the mean wall time of this run's cells
};

class BenchRunner {
 public:
  // Checks the settings; throws InputError naming what is wrong.
  explicit BenchRunner(BenchSettings settings);
  // Writes config.json on the first run and refuses (WriteBenchConfig) to resume with another
  // configuration; then runs every unrecorded cell, `jobs` at a time, calling
  // `progress` whenever something changes. Returns the number of cells recorded by this run.
  // `stop` (may be null) set: no new cell starts, running ones are stopped and not recorded.
  int Run(const std::function<void(const BenchProgress&)>& progress,
          const std::atomic<bool>* stop = nullptr);

 private:
  BenchSettings settings_;
};

}  // namespace replan
