// `replan motion-suite`: run every step of the tasks' reference solutions over seeds with the
// motion controller and write the success table (docs/tasks.md, "Reference solutions").
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "replan/bench/motion_suite.h"
#include "replan/bench/solution.h"
#include "replan/bench/task.h"
#include "replan/cli/commands.h"
#include "replan/common/error.h"
#include "replan/common/jsonl.h"
#include "replan/common/strings.h"

namespace {
namespace fs = std::filesystem;

struct SuiteOptions {
  std::string tasks;  // empty: every task with a reference solution in the task folders
  int seeds = 20;
  int first_seed = 0;
  int threads = 2;
  std::string out = "docs/results/motion-suite.md";
  std::string json;
  bool resume = false;
  bool report = false;
  bool quiet = false;
};

// The command line as the process got it.
std::string CommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string line;
  size_t start = 0;
  for (size_t i = 0; i <= raw.size(); ++i) {
    if (i < raw.size() && raw[i] != '\0') continue;
    if (i > start) {
      std::string arg = raw.substr(start, i - start);
      if (arg.find_first_of(" \t\"'") != std::string::npos) arg = "'" + arg + "'";
      line += (line.empty() ? "" : " ") + arg;
    }
    start = i + 1;
  }
  return line;
}

std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

std::string Today() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", std::localtime(&now));
  return buf;
}

// The `## Notes` section of an existing results file, kept when the table is rewritten.
std::string ExistingNotes(const fs::path& out) {
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.rfind("## Notes", 0) == 0) return text;
  const size_t at = text.find("\n## Notes");
  return at == std::string::npos ? "" : text.substr(at + 1);
}

void WriteResults(const SuiteOptions& opts, const std::vector<replan::SuiteRecord>& records,
                  const fs::path& jsonl) {
  const fs::path out(opts.out);
  const std::string notes = ExistingNotes(out);
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  std::ofstream file(out);
  if (!file) throw replan::InputError(fmt::format("cannot write '{}'", opts.out));
  file
      << "# Motion suite\n\n"
      << "Every step of each task's reference solution (`tasks/rc/<id>.solution.yaml`) run by the\n"
      << "motion controller, each from the state the previous step left; a chain stops at its\n"
      << "first failed step. Seeds " << opts.first_seed << "–" << opts.seeds - 1
      << " (the task's seed and the MPC's noise seed)"
      << (opts.report ? ", those recorded; the success column counts them" : "") << ".\n\n"
      << "- command: `" << CommandLine() << "`"
      << (opts.report   ? " (table from the recorded runs)"
          : opts.resume ? " (resumed)"
                        : "")
      << "\n"
      << "- date: " << Today() << "\n"
      << "- machine: " << CpuModel() << ", nproc " << std::thread::hardware_concurrency() << "\n"
      << "- records: `" << jsonl.string() << "`\n\n"
      << "Success is over the seeds in which the step ran; medians are over those runs, failures\n"
      << "included; wall time includes the retract after each step.\n\n"
      << replan::FormatSuiteTable(records);
  if (!notes.empty()) file << "\n" << notes;
}

int Run(const SuiteOptions& opts) {
  if (opts.first_seed >= opts.seeds) {
    throw replan::InputError(fmt::format(
        "--first-seed {} runs no seed: it must be below --seeds {}", opts.first_seed, opts.seeds));
  }
  std::vector<std::string> ids = replan::SplitCommaList(opts.tasks);
  if (opts.tasks.empty()) {
    for (const auto& file : replan::ListTaskFiles(replan::TaskDirs())) {
      const std::string stem = file.stem().string();
      if (stem.find('.') != std::string::npos) continue;  // <id>.solution.yaml
      std::filesystem::path solution = file.parent_path() / (stem + ".solution.yaml");
      if (std::filesystem::exists(solution)) ids.push_back(stem);
    }
  }
  if (ids.empty()) throw replan::InputError("--tasks: give at least one task id");
  // Load everything first so a bad file fails before any time is spent.
  std::vector<replan::Task> tasks;
  std::vector<replan::Solution> solutions;
  for (const std::string& id : ids) {
    tasks.push_back(replan::LoadTask(id));
    solutions.push_back(replan::LoadSolutionOf(id));
  }
  // Only now, with every file read, are the records touched.
  const fs::path jsonl = fs::path(opts.out).replace_extension(".jsonl");
  if (jsonl.has_parent_path()) fs::create_directories(jsonl.parent_path());
  std::vector<replan::SuiteRecord> done;
  if (opts.resume || opts.report) {
    // A record cut off by a kill: dropped, so its seed runs again and the next record starts
    // on a line of its own.
    if (opts.resume && replan::DropIncompleteLastLine(jsonl)) {
      std::cerr << "dropped an incomplete last record from " << jsonl.string()
                << "; its seed runs again\n";
    }
    done = replan::ReadSuiteRecords(jsonl);
  } else {
    std::ofstream truncate(jsonl, std::ios::trunc);
  }
  replan::MotionSettings settings;
  settings.sampling.num_threads = opts.threads;
  std::vector<replan::SuiteRecord> records;
  const auto start = std::chrono::steady_clock::now();
  for (size_t t = 0; t < tasks.size(); ++t) {
    for (auto& r : replan::LatestSuiteRecords(done, tasks[t].id, opts.seeds, opts.first_seed)) {
      records.push_back(std::move(r));
    }
    if (opts.report) continue;
    for (uint64_t seed :
         replan::PendingSuiteSeeds(done, tasks[t].id, opts.seeds, opts.first_seed)) {
      replan::SuiteProgressFn progress;
      if (!opts.quiet) {
        progress = [&](const replan::SuiteProgress& p) {
          if (p.motion.step % 10 != 0) return;
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::cerr << fmt::format("\r[{:5.0f} s] {} seed {}/{} step {}/{} '{}' {} {} {:4d} "
                                   "primary {:7.4f}   ",
                                   elapsed, *p.task, p.seed + 1, opts.seeds, p.step + 1,
                                   p.num_steps, *p.step_name,
                                   p.motion.retracting ? "retract" : "attempt", p.motion.attempt,
                                   p.motion.step, p.motion.primary_cost)
                    << std::flush;
        };
      }
      replan::SuiteRecord record =
          replan::RunSuiteSeed(tasks[t], solutions[t], seed, settings, progress);
      replan::AppendSuiteRecord(jsonl, record);
      if (!opts.quiet) {
        std::string steps;
        for (const auto& s : record.steps) {
          steps += fmt::format(" {}:{}", s.name, s.run ? (s.success ? "ok" : s.reason) : "-");
        }
        std::cerr << fmt::format("\r{} seed {}: {} ({:.0f} s);{}\n", record.task, seed,
                                 record.chain_success() ? "chain ok" : "chain FAILED",
                                 record.wall_time_s, steps);
      }
      records.push_back(std::move(record));
    }
  }
  if (opts.report && records.empty()) {
    throw replan::InputError(fmt::format(
        "--report: no records of {} in {}; run the suite without --report first",
        replan::JoinNames(ids), jsonl.string()));
  }
  WriteResults(opts, records, jsonl);
  const std::string table = replan::FormatSuiteTable(records);
  std::cout << table;
  if (!opts.json.empty()) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& r : records) all.push_back(replan::ToJson(r));
    std::ofstream(opts.json) << replan::DumpJson(all, 2) << "\n";
  }
  return 0;
}

}  // namespace

REPLAN_COMMAND(MotionSuite) {
  auto opts = std::make_shared<SuiteOptions>();
  auto* sub = app.add_subcommand(
      "motion-suite", "Run the tasks' reference solutions over seeds and tabulate motion success");
  sub->add_option("--tasks", opts->tasks,
                  "comma-separated task ids (default: every task with a reference solution)");
  sub->add_option("--seeds", opts->seeds, "seeds 0..N-1 per task")->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--first-seed", opts->first_seed,
                  "start at this seed (seeds K..N-1): splits one run over processes, each with "
                  "its own --out, then --report on the joined .jsonl")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--threads", opts->threads, "MPC rollout threads")->capture_default_str();
  sub->add_option("--out", opts->out, "Markdown results; records go to the same path as .jsonl")
      ->capture_default_str();
  sub->add_option("--json", opts->json, "also write every record as one JSON array to this file");
  sub->add_flag("--resume", opts->resume, "keep the .jsonl records already there and skip them");
  sub->add_flag("--report", opts->report,
                "run nothing: write the table from the .jsonl records of these tasks and seeds");
  sub->add_flag("--quiet", opts->quiet, "no progress line");
  return [opts]() -> int { return Run(*opts); };
}
