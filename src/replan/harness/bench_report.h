// Tables of a benchmark's records: success per method and task with Wilson 95 % intervals and
// an average column (the paper's layout: methods as rows, tasks as columns), as Markdown and CSV.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace replan {

// The Wilson score interval (95 %) of `successes` out of `trials`, as fractions; {0, 1} for none.
std::pair<double, double> WilsonInterval(int successes, int trials);

// The last record of every (task, method, seed) cell, in the order cells first appear: a merged set
// of records may hold re-runs, and the latest one counts.
std::vector<nlohmann::json> LatestRecords(const std::vector<nlohmann::json>& records);

// Published success rates (%) by method and task, e.g. a paper's table, to show beside ours.
using PublishedFigures = std::map<std::string, std::map<std::string, double>>;
// Reads a CSV with the header "method,task,success_percent"; throws InputError naming the file
// and line of anything else.
PublishedFigures LoadPublishedFigures(const std::filesystem::path& csv);
// The benchmark's published figures: the first `published.csv` in the task folders
// ($REPLAN_TASKS, then the source tree's tasks/rc), or none.
PublishedFigures DefaultPublishedFigures();

// The published figures of `method` for `tasks` in order (none where not published) and their
// mean over those published; nullopt when the method has none.
struct PublishedRow {
  std::vector<std::optional<double>> values;
  std::optional<double> mean;
};
std::optional<PublishedRow> PublishedRowOf(const PublishedFigures& published, const std::string& method,
                                           const std::vector<std::string>& tasks);

struct BenchTable {
  std::vector<std::string> tasks, methods;  // in the order the records first name them
  // successes and trials per (method, task)
  std::vector<std::vector<std::pair<int, int>>> cells;
};
// Counts the records (the last record of a cell wins, so a merged set may hold re-runs).
BenchTable Tabulate(const std::vector<nlohmann::json>& records);
// `published`: a row of published figures under each method that has them.
std::string TableMarkdown(const BenchTable& table, const PublishedFigures& published = {});
std::string TableCsv(const BenchTable& table);
// Failed cells per method and failure cause (the records' failure_cause).
std::map<std::string, std::map<std::string, int>> FailureCauseCounts(const std::vector<nlohmann::json>& records);
// The same as a Markdown table.
std::string FailureCausesMarkdown(const std::vector<nlohmann::json>& records);

// What one (method, task) cell of the table cost, averaged over its runs.
struct CellStats {
  std::string method, task;
  int runs = 0;
  double role_calls = 0, tokens = 0, motion_calls = 0, replans = 0;  // means per run
  double sim_s = 0, wall_s = 0;                                       // means per run
  double motion_s = 0, observe_s = 0, role_s = 0;                     // wall time, means per run
  double cost_usd = 0;                                                // total over the runs
};
std::vector<CellStats> CellStatistics(const std::vector<nlohmann::json>& records);
std::string CellStatsMarkdown(const std::vector<CellStats>& stats);

}  // namespace replan
