// Tables of a benchmark's records: success per method and task with Wilson 95 % intervals and
// an average column (the paper's layout: methods as rows, tasks as columns), as Markdown and CSV.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace replan {

// The Wilson score interval (95 %) of `successes` out of `trials`, as fractions; {0, 1} for none.
std::pair<double, double> WilsonInterval(int successes, int trials);

struct BenchTable {
  std::vector<std::string> tasks, methods;  // in the order the records first name them
  // successes and trials per (method, task)
  std::vector<std::vector<std::pair<int, int>>> cells;
};
// Counts the records (the last record of a cell wins, so a merged set may hold re-runs).
BenchTable Tabulate(const std::vector<nlohmann::json>& records);
std::string TableMarkdown(const BenchTable& table);
std::string TableCsv(const BenchTable& table);
// Failed cells per method and failure cause (the records' failure_cause), as Markdown.
std::string FailureCausesMarkdown(const std::vector<nlohmann::json>& records);

}  // namespace replan
