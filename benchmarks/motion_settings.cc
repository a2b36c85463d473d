// Measures motion settings against a baseline in the same run: the steps of tasks' reference
// solutions, chained as the motion suite runs them (each from the state the previous one left),
// over a few seeds, once with the baseline settings and once with the changed ones, alternating
// per seed so both see the same machine load. Prints, per primitive, the success and the
// real-time factor (simulated seconds, retract included, per wall second) of both and the ratio
// new/old; then the totals.
//
//   ./build/motion_settings --tasks t1,t5 --seeds 3 --set rollouts=20 --set horizon_s=0.4
//   ./build/motion_settings --tasks t2 --seeds 5 --base-set threads=1 --set threads=2
//   ./build/motion_settings --keys            # every key with its range
//
// --records FILE keeps one JSON line per (task, seed, variant) and resumes from it: a seed
// already recorded with the same settings is not run again, so a long grid can be stopped and
// re-run, or split by task over several processes (one file each) and printed together with
// --report FILE... .
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/bench/motion_suite.h"
#include "replan/bench/solution.h"
#include "replan/bench/task.h"
#include "replan/common/build_info.h"
#include "replan/common/error.h"
#include "replan/common/jsonl.h"
#include "replan/common/strings.h"
#include "replan/control/motion_settings_text.h"

namespace {

using nlohmann::json;

struct Cell {
  std::string variant;   // "base" or "new"
  std::string settings;  // DescribeMotionSettings of the variant
  replan::SuiteRecord record;
};

json ToJson(const Cell& c) {
  return {{"variant", c.variant}, {"settings", c.settings}, {"commit", replan::BuildCommit()},
          {"record", replan::ToJson(c.record)}};
}

std::vector<Cell> ReadCells(const std::filesystem::path& file) {
  std::vector<Cell> cells;
  // A line that is not one of this program's records is left out: that seed runs again.
  replan::ForEachJsonLine(file, [&](const json& j, int) {
    if (!j.is_object() || !j.contains("variant") || !j.at("variant").is_string() ||
        !j.contains("settings") || !j.at("settings").is_string() || !j.contains("record")) {
      return;
    }
    if (auto record = replan::ParseSuiteRecord(j.at("record"))) {
      cells.push_back({j.at("variant").get<std::string>(), j.at("settings").get<std::string>(),
                       std::move(*record)});
    }
  });
  return cells;
}

const Cell* Find(const std::vector<Cell>& cells, const std::string& variant,
                 const std::string& settings, const std::string& task, uint64_t seed) {
  for (const Cell& c : cells) {
    if (c.variant == variant && c.settings == settings && c.record.task == task &&
        c.record.seed == seed) {
      return &c;
    }
  }
  return nullptr;
}

// Sums of one primitive (or of everything) for one variant.
struct Sums {
  int runs = 0, successes = 0;
  double sim_s = 0, wall_s = 0;
  void Add(const replan::SuiteStepRecord& s) {
    if (!s.run) return;
    ++runs;
    successes += s.success ? 1 : 0;
    sim_s += s.sim_time_s;
    wall_s += s.wall_time_s;
  }
  double factor() const { return wall_s > 0 ? sim_s / wall_s : 0; }
};

std::string Rate(const Sums& s) {
  return s.runs ? fmt::format("{}/{}", s.successes, s.runs) : "–";
}

void PrintTable(const std::vector<Cell>& cells, const std::string& base_settings,
                const std::string& new_settings) {
  // Rows in order of first appearance, a task's steps together.
  std::vector<std::pair<std::string, std::string>> rows;
  std::map<std::pair<std::string, std::string>, std::map<std::string, Sums>> sums;
  std::map<std::string, Sums> total;
  std::map<std::string, std::pair<int, int>> chains;  // variant -> (chain successes, seeds)
  for (const Cell& c : cells) {
    const bool is_base = c.variant == "base" && c.settings == base_settings;
    const bool is_new = c.variant == "new" && c.settings == new_settings;
    if (!is_base && !is_new) continue;
    chains[c.variant].first += c.record.chain_success() ? 1 : 0;
    chains[c.variant].second += 1;
    for (const auto& s : c.record.steps) {
      const auto key = std::make_pair(c.record.task, s.name);
      if (std::find(rows.begin(), rows.end(), key) == rows.end()) rows.push_back(key);
      sums[key][c.variant].Add(s);
      total[c.variant].Add(s);
    }
  }
  std::printf("| task | primitive | success (base) | success (new) | real-time factor (base) | "
              "real-time factor (new) | new / base |\n|---|---|---|---|---|---|---|\n");
  auto line = [](const std::string& task, const std::string& step, const Sums& b, const Sums& n) {
    std::printf("| %s | %s | %s | %s | %.2f | %.2f | %s |\n", task.c_str(), step.c_str(),
                Rate(b).c_str(), Rate(n).c_str(), b.factor(), n.factor(),
                b.factor() > 0 && n.runs ? fmt::format("{:.2f}", n.factor() / b.factor()).c_str()
                                         : "–");
  };
  for (const auto& key : rows) line(key.first, key.second, sums[key]["base"], sums[key]["new"]);
  line("all", "all", total["base"], total["new"]);
  std::printf("\nchains: base %d/%d, new %d/%d\nwall time: base %.0f s, new %.0f s\n",
              chains["base"].first, chains["base"].second, chains["new"].first,
              chains["new"].second, total["base"].wall_s, total["new"].wall_s);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Motion settings against a baseline measured in the same run"};
  std::string task_list = "t1,t2,t5";
  int seeds = 3, first_seed = 0, threads = 2;
  std::vector<std::string> changes, base_changes, report_files;
  std::string records_file;
  bool keys = false, base_only = false, new_only = false;
  app.add_option("--tasks", task_list, "task ids with reference solutions, comma-separated");
  app.add_option("--seeds", seeds, "seeds first..seeds-1")->check(CLI::Range(1, 1000));
  app.add_option("--first-seed", first_seed, "first seed")->check(CLI::Range(0, 999));
  app.add_option("--threads", threads, "rollout threads of both variants")->check(CLI::Range(1, 64));
  app.add_option("--set", changes, "key=value of the new variant (repeatable; see --keys)");
  app.add_option("--base-set", base_changes, "key=value of the baseline (default: today's settings)");
  app.add_option("--records", records_file, "JSONL file to record into and resume from");
  app.add_option("--report", report_files, "print the table of these records files and exit");
  app.add_flag("--keys", keys, "list the setting keys and exit");
  app.add_flag("--base-only", base_only, "run only the baseline (to split the work)");
  app.add_flag("--new-only", new_only, "run only the new variant (to split the work)");
  CLI11_PARSE(app, argc, argv);
  if (keys) {
    for (const auto& k : replan::MotionSettingKeys()) std::printf("%-28s %s\n", k.name.c_str(), k.help.c_str());
    return 0;
  }
  try {
    replan::MotionSettings base, changed;
    base.sampling.num_threads = changed.sampling.num_threads = threads;
    for (const auto& c : base_changes) replan::ApplyMotionSetting(base, c);
    for (const auto& c : changes) replan::ApplyMotionSetting(changed, c);
    const std::string base_settings = replan::DescribeMotionSettings(base);
    const std::string new_settings = replan::DescribeMotionSettings(changed);
    std::printf("commit %s\nbase: %s\nnew:  %s\n", replan::BuildCommit(),
                replan::DescribeMotionSettingChanges(base).c_str(),
                replan::DescribeMotionSettingChanges(changed).c_str());
    if (!report_files.empty()) {
      std::vector<Cell> all;
      for (const auto& f : report_files) {
        if (!std::filesystem::exists(f)) throw replan::InputError(fmt::format("--report: no file '{}'", f));
        for (auto& c : ReadCells(f)) all.push_back(std::move(c));
      }
      PrintTable(all, base_settings, new_settings);
      return 0;
    }
    const std::vector<std::string> ids = replan::SplitCommaList(task_list);
    if (ids.empty()) throw replan::InputError("--tasks: give at least one task id");
    std::vector<replan::Task> tasks;
    std::vector<replan::Solution> solutions;
    for (const auto& id : ids) {
      tasks.push_back(replan::LoadTask(id));
      solutions.push_back(replan::LoadSolutionOf(id));
    }
    std::vector<Cell> cells;
    if (!records_file.empty()) {
      replan::DropIncompleteLastLine(records_file);
      cells = ReadCells(records_file);
    }
    const auto start = std::chrono::steady_clock::now();
    for (size_t t = 0; t < tasks.size(); ++t) {
      for (int seed = first_seed; seed < seeds; ++seed) {
        for (const bool is_new : {false, true}) {
          if ((is_new && base_only) || (!is_new && new_only)) continue;
          const std::string variant = is_new ? "new" : "base";
          const std::string& settings = is_new ? new_settings : base_settings;
          if (Find(cells, variant, settings, tasks[t].id, seed)) continue;
          Cell cell{variant, settings,
                    replan::RunSuiteSeed(tasks[t], solutions[t], seed, is_new ? changed : base)};
          if (!records_file.empty()) replan::AppendJsonLine(records_file, ToJson(cell));
          std::string steps;
          for (const auto& s : cell.record.steps) {
            steps += fmt::format(" {}:{}({:.2f}x)", s.name, s.run ? (s.success ? "ok" : s.reason) : "-",
                                 s.wall_time_s > 0 ? s.sim_time_s / s.wall_time_s : 0.0);
          }
          std::fprintf(stderr, "[%5.0f s] %s seed %d %-4s %s;%s\n",
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                       tasks[t].id.c_str(), seed, variant.c_str(),
                       cell.record.chain_success() ? "chain ok" : "chain FAILED", steps.c_str());
          cells.push_back(std::move(cell));
        }
      }
    }
    PrintTable(cells, base_settings, new_settings);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "motion_settings: %s\n", e.what());
    return 2;
  }
  return 0;
}
