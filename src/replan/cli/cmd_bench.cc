// `replan bench`: the benchmark grid, each cell a `replan run` process, resumable; and
// `replan report`: the success table of a results folder.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "replan/cli/commands.h"
#include "replan/common/error.h"
#include "replan/common/strings.h"
#include "replan/harness/bench_report.h"
#include "replan/harness/bench_runner.h"
#include "replan/harness/results_page.h"
#include "replan/harness/bench_slurm.h"
#include "replan/harness/run_page.h"

namespace {

std::atomic<bool> g_bench_stop{false};

void OnBenchInterrupt(int) {
  g_bench_stop = true;
  std::signal(SIGINT, SIG_DFL);
}

// This executable's own path, to run the cells with.
std::string SelfPath() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  return n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string("replan");
}

struct BenchOptions {
  std::string tasks, methods = "replan", shard = "0/1", run_args;
  replan::BenchSettings settings;
  int slurm_shards = 0;  // > 0: write a Slurm array script of this many shards instead of running
  bool quiet = false;
};

}  // namespace

REPLAN_COMMAND(Bench) {
  auto o = std::make_shared<BenchOptions>();
  auto* sub = app.add_subcommand("bench", "Run the agent over tasks x methods x seeds, resumably");
  sub->add_option("--tasks", o->tasks, "comma-separated task ids or files")->required();
  sub->add_option("--methods", o->methods, "comma-separated methods")->capture_default_str();
  sub->add_option("--seeds", o->settings.seeds, "seeds first-seed..N-1")->capture_default_str();
  sub->add_option("--first-seed", o->settings.first_seed, "first seed")->capture_default_str();
  sub->add_option("--llm", o->settings.llm, "model spec of every cell, or offline")->capture_default_str();
  sub->add_option("--jobs", o->settings.jobs, "cells at once, one process each")->capture_default_str();
  sub->add_option("--threads", o->settings.threads, "MPC threads per cell")->capture_default_str();
  auto* shard =
      sub->add_option("--shard", o->shard, "i/n: run the cells with index % n == i")->capture_default_str();
  sub->add_option("--cell-timeout", o->settings.cell_timeout_s, "wall-clock limit per cell, s")
      ->capture_default_str();
  sub->add_option("--run-args", o->run_args, "more `replan run` options for every cell, e.g. \"--max-depth 1\"");
  sub->add_option("--out", o->settings.out, "results folder (records.jsonl, config.json, runs/)")->required();
  sub->add_flag("--quiet", o->quiet, "no progress line");
  sub->add_option("--slurm", o->slurm_shards,
                  "N: instead of running, write <out>/bench.sbatch, a Slurm job array of N shards")
      ->check(CLI::Range(1, 1 << 20))
      ->excludes(shard);
  return [o]() -> int {
    replan::BenchSettings s = o->settings;
    s.tasks = replan::SplitCommaList(o->tasks);
    s.methods = replan::SplitCommaList(o->methods);
    std::stringstream args(o->run_args);
    for (std::string a; args >> a;) s.run_args.push_back(a);
    const size_t slash = o->shard.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("");
      s.shard = std::stoi(o->shard.substr(0, slash));
      s.shards = std::stoi(o->shard.substr(slash + 1));
    } catch (const std::exception&) {
      throw replan::InputError("--shard must be i/n, e.g. 0/4; got '" + o->shard + "'");
    }
    s.binary = SelfPath();
    if (o->slurm_shards > 0) {
      s.shard = 0;
      s.shards = o->slurm_shards;
      replan::BenchRunner check(s);  // the same checks as a run
      const auto script = replan::WriteSlurmScript(s);
      std::cout << fmt::format(
          "wrote {}: a job array of {} shards, --cpus-per-task {} (jobs x threads); submit it with\n"
          "  sbatch {}\n",
          script.string(), s.shards, s.jobs * s.threads, replan::ShellQuote(script.string()));
      return 0;
    }
    replan::BenchRunner runner(s);
    g_bench_stop = false;
    // Ctrl-C, or SIGTERM from a scheduler cancelling the job or ending its time: stop, and record
    // none of the cells in flight.
    auto previous_int = std::signal(SIGINT, OnBenchInterrupt);
    auto previous_term = std::signal(SIGTERM, OnBenchInterrupt);
    const bool quiet = o->quiet;
    const int done = runner.Run(
        [quiet](const replan::BenchProgress& p) {
          if (quiet) return;
          std::cerr << fmt::format("\rcells {}/{} recorded ({} before), {} running, {} failed, ETA {:.0f} min   ",
                                   p.skipped + p.done, p.total, p.skipped, p.running, p.failed,
                                   p.eta_s / 60)
                    << std::flush;
        },
        &g_bench_stop);
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
    if (!quiet) std::cerr << "\n";
    const auto records = replan::ReadBenchRecords(s.out);
    std::cout << fmt::format("{} cells recorded by this run; records in {}\n\n{}\n{}", done,
                             replan::RecordsFile(s).string(),
                             replan::TableMarkdown(replan::Tabulate(records)),
                             replan::FailureCausesMarkdown(records));
    return g_bench_stop ? 130 : 0;
  };
}

REPLAN_COMMAND(Report) {
  struct Options {
    std::vector<std::string> dirs;
    std::string published;
    bool no_published = false;
  };
  auto o = std::make_shared<Options>();
  auto* sub = app.add_subcommand(
      "report",
      "Write table.md, table.csv, plots and index.html of benchmark results folders, or a run folder's "
      "report.html");
  sub->add_option("dirs", o->dirs,
                  "results folders (their records*.jsonl are merged; the first gets the tables and "
                  "pages), or run folders (each gets its report.html)")
      ->required();
  sub->add_option("--published", o->published,
                  "CSV of published success rates (method,task,success_percent) to show beside ours; "
                  "default: published.csv of the task folders");
  sub->add_flag("--no-published", o->no_published, "show no published figures");
  return [o]() -> int {
    const auto& dirs = o->dirs;
    if (std::filesystem::exists(std::filesystem::path(dirs.front()) / "trace.jsonl")) {
      for (const auto& d : dirs) std::cout << replan::WriteRunPage(d).string() << "\n";
      return 0;
    }
    std::vector<nlohmann::json> records;
    for (const auto& d : dirs) {
      auto r = replan::ReadBenchRecords(d);
      if (r.empty()) throw replan::InputError("'" + d + "' holds no records*.jsonl records");
      records.insert(records.end(), r.begin(), r.end());
    }
    const replan::PublishedFigures published =
        o->no_published ? replan::PublishedFigures{}
        : o->published.empty() ? replan::DefaultPublishedFigures()
                               : replan::LoadPublishedFigures(o->published);
    const std::filesystem::path out = dirs.front();
    replan::FillFromTraces(records, out);
    const auto table = replan::Tabulate(records);
    const std::string md = replan::TableMarkdown(table, published) + "\n" +
                           replan::FailureCausesMarkdown(records) + "\n" +
                           replan::CellStatsMarkdown(replan::CellStatistics(records));
    std::ofstream(out / "table.md") << md;
    std::ofstream(out / "table.csv") << replan::TableCsv(table);
    const auto page = replan::WriteResultsPage(out, records, published);
    std::cout << md << "\n";
    for (const auto& w : page.warnings) std::cerr << "warning: " << w << "\n";
    std::cout << "wrote " << (out / "table.md").string() << ", table.csv, " << page.plots.size()
              << " plots and " << page.index.string() << "\n";
    return 0;
  };
}
