// The results folder's tables and pages: published figures beside ours, what each cell cost,
// index.html linking every run's page, and the plots gnuplot draws.
#include "replan/harness/results_page.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "replan/agent/trace.h"
#include "replan/common/error.h"
#include "replan/harness/bench_report.h"

namespace replan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path FreshDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("replan_results_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json Record(const std::string& task, const std::string& method, int seed, bool success,
            const fs::path& run_dir = {}) {
  return {{"task", task},
          {"method", method},
          {"seed", seed},
          {"success", success},
          {"failure_cause", success ? "" : "motion failed"},
          {"wall_s", 100.0},
          {"motion_time_s", 60.0},
          {"observe_time_s", 10.0},
          {"role_calls", 8},
          {"input_tokens", 1000},
          {"output_tokens", 200},
          {"cost_usd", 0.5},
          {"roles", {{"planner", {{"latency_s", 4.0}}}, {"verifier", {{"latency_s", 1.0}}}}},
          {"run_dir", run_dir.string()}};
}

TEST(PublishedFigures, AreReadWithTheirHeaderAndBadLinesAreNamed) {
  const fs::path dir = FreshDir("published");
  std::ofstream(dir / "ok.csv") << "# a comment\nmethod,task,success_percent\nreplan,alpha,60\nl2r,alpha,0\n";
  const auto figures = LoadPublishedFigures(dir / "ok.csv");
  EXPECT_EQ(figures.at("replan").at("alpha"), 60);
  EXPECT_EQ(figures.at("l2r").at("alpha"), 0);

  std::ofstream(dir / "bad.csv") << "method,task,success_percent\nreplan,alpha,60\nreplan,beta,160\n";
  try {
    LoadPublishedFigures(dir / "bad.csv");
    FAIL() << "a percentage above 100 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "noheader.csv") << "replan,alpha,60\n";
  EXPECT_THROW(LoadPublishedFigures(dir / "noheader.csv"), InputError);
  EXPECT_THROW(LoadPublishedFigures(dir / "missing.csv"), InputError);
}

TEST(PublishedFigures, TheBenchmarksOwnAreFoundAndCoverEveryMethod) {
  const auto figures = DefaultPublishedFigures();
  for (const char* method : {"replan", "no-verifier", "no-perceiver", "no-replan", "l2r"}) {
    EXPECT_TRUE(figures.count(method)) << method;
  }
}

TEST(BenchTable, PublishedRowsSitUnderTheirMethodAndReRunsCountOnce) {
  std::vector<json> records = {Record("alpha", "replan", 0, false), Record("alpha", "replan", 0, true),
                               Record("alpha", "replan", 1, true), Record("beta", "l2r", 0, false)};
  const auto table = Tabulate(records);
  EXPECT_EQ(table.cells[0][0], (std::pair<int, int>{2, 2}));  // the re-run of seed 0 replaced its first run
  const std::string md = TableMarkdown(table, {{"replan", {{"alpha", 60}}}});
  const size_t ours = md.find("| replan | 100 (2/2");
  const size_t published = md.find("| ↳ published | 60 | – | 60.0 |");
  ASSERT_NE(ours, std::string::npos) << md;
  ASSERT_NE(published, std::string::npos) << md;
  EXPECT_LT(ours, published);
  EXPECT_LT(published, md.find("| l2r |"));
}

TEST(BenchTable, MethodsComeInThePapersOrder) {
  const auto table = Tabulate({Record("alpha", "l2r", 0, false), Record("alpha", "mine", 0, true),
                               Record("alpha", "no-replan", 0, false), Record("alpha", "replan", 0, true)});
  EXPECT_EQ(table.methods, (std::vector<std::string>{"replan", "no-replan", "l2r", "mine"}));
  const auto tasks = Tabulate({Record("t10", "replan", 0, true), Record("t2", "replan", 0, true),
                               Record("t1", "replan", 0, true)});
  EXPECT_EQ(tasks.tasks, (std::vector<std::string>{"t1", "t2", "t10"}));
  EXPECT_EQ(table.cells[0][0], (std::pair<int, int>{1, 1}));
  EXPECT_EQ(table.cells[3][0], (std::pair<int, int>{1, 1}));
}

TEST(CellStatistics, AveragesEachCellsRunsAndTotalsItsCost) {
  auto second = Record("alpha", "replan", 1, true);
  second["wall_s"] = 200.0;
  second["role_calls"] = 4;
  const auto stats = CellStatistics({Record("alpha", "replan", 0, true), second});
  ASSERT_EQ(stats.size(), 1u);
  EXPECT_EQ(stats[0].runs, 2);
  EXPECT_DOUBLE_EQ(stats[0].wall_s, 150.0);
  EXPECT_DOUBLE_EQ(stats[0].role_calls, 6.0);
  EXPECT_DOUBLE_EQ(stats[0].tokens, 1200.0);
  EXPECT_DOUBLE_EQ(stats[0].role_s, 5.0);
  EXPECT_DOUBLE_EQ(stats[0].cost_usd, 1.0);
  EXPECT_NE(CellStatsMarkdown(stats).find("| replan | alpha | 2 | 6.0 | 1200 | 1.00 |"), std::string::npos);
}

TEST(GnuplotScript, QuotesNamesAndDrawsEverySeries) {
  const std::string script =
      GnuplotScript("success", "/tmp/d.tsv", "/tmp/o.svg", "svg", {"replan", "it's ours"});
  EXPECT_NE(script.find("title 'it''s ours'"), std::string::npos) << script;
  EXPECT_NE(script.find("using ($0-0.200):2 with boxes"), std::string::npos) << script;
  EXPECT_NE(script.find("using ($0+0.200):5:6:7 with yerrorbars"), std::string::npos) << script;
  EXPECT_NE(script.find("set output '/tmp/o.svg'"), std::string::npos);
}

TEST(ResultsPage, LinksEveryRunsPageAndEmbedsThePlots) {
  const fs::path results = FreshDir("page");
  const fs::path run = results / "runs" / "alpha-replan-s0";
  {
    Trace trace(run);
    trace.Write({{"event", "config"}, {"task", "alpha"}, {"instruction", "Open the <drawer>"}});
    trace.Write({{"event", "task_result"}, {"task_success", true}, {"judged_by", "task predicate"}});
  }
  // A record from another machine: its run folder is found under runs/ by name.
  const std::vector<json> records = {Record("alpha", "replan", 0, true, "/elsewhere/runs/alpha-replan-s0"),
                                     Record("alpha", "l2r", 0, false, run.parent_path() / "alpha-l2r-s0")};
  const auto out = WriteResultsPage(results, records, {{"replan", {{"alpha", 60}}}});
  const std::string html = Read(out.index);
  EXPECT_NE(html.find("href=\"runs/alpha-replan-s0/report.html\""), std::string::npos) << html;
  EXPECT_TRUE(fs::exists(run / "report.html")) << "the missing run page is written";
  EXPECT_NE(html.find("↳ published"), std::string::npos);
  EXPECT_NE(html.find("motion failed"), std::string::npos);
  ASSERT_TRUE(out.warnings.empty()) << out.warnings.front();
  ASSERT_EQ(out.plots.size(), 4u);
  for (const auto& p : out.plots) EXPECT_GT(fs::file_size(p), 1000u) << p;
  EXPECT_NE(html.find("<img src=\"plots/success.svg\""), std::string::npos);
  EXPECT_NE(html.find("<img src=\"plots/time.svg\""), std::string::npos);
  EXPECT_NE(Read(results / "plots" / "time.tsv").find("replan\t60.00\t10.00\t5.00\t25.00"), std::string::npos)
      << Read(results / "plots" / "time.tsv");
}

TEST(ResultsPage, OlderRecordsGetTheTimeSplitFromTheirTrace) {
  const fs::path results = FreshDir("older");
  const fs::path run = results / "runs" / "alpha-replan-s0";
  {
    Trace trace(run);
    trace.Write({{"event", "motion"}, {"result", {{"success", true}, {"wall_time_s", 7.5}, {"sim_time_s", 2.0}}}});
    trace.Write({{"event", "run_end"}, {"agent_success", true}, {"observe_time_s", 1.5}});
    trace.Write({{"event", "task_result"}, {"task_success", true}});
  }
  std::vector<json> records = {{{"task", "alpha"}, {"method", "replan"}, {"seed", 0}, {"success", true},
                                {"run_dir", run.string()}, {"wall_s", 12.0}}};
  FillFromTraces(records, results);
  EXPECT_DOUBLE_EQ(records[0]["motion_time_s"].get<double>(), 7.5);
  EXPECT_DOUBLE_EQ(records[0]["observe_time_s"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(records[0]["wall_s"].get<double>(), 12.0) << "what the record holds is kept";
}

}  // namespace
}  // namespace replan
