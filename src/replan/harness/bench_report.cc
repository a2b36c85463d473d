#include "replan/harness/bench_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace replan {

std::pair<double, double> WilsonInterval(int k, int n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959964, p = static_cast<double>(k) / n;
  const double denom = 1 + z * z / n;
  const double centre = (p + z * z / (2 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

BenchTable Tabulate(const std::vector<nlohmann::json>& records) {
  BenchTable t;
  std::map<std::string, bool> last;  // cell key -> success
  auto index = [](std::vector<std::string>& list, const std::string& name) {
    auto it = std::find(list.begin(), list.end(), name);
    if (it != list.end()) return static_cast<size_t>(it - list.begin());
    list.push_back(name);
    return list.size() - 1;
  };
  for (const auto& r : records) {
    const std::string task = r.value("task", ""), method = r.value("method", "");
    index(t.tasks, task);
    index(t.methods, method);
    last[fmt::format("{}|{}|{}", method, task, r.value("seed", uint64_t{0}))] = r.value("success", false);
  }
  t.cells.assign(t.methods.size(), std::vector<std::pair<int, int>>(t.tasks.size(), {0, 0}));
  for (const auto& [key, ok] : last) {
    const size_t a = key.find('|'), b = key.find('|', a + 1);
    const size_t m = index(t.methods, key.substr(0, a));
    const size_t k = index(t.tasks, key.substr(a + 1, b - a - 1));
    t.cells[m][k].first += ok;
    t.cells[m][k].second += 1;
  }
  return t;
}

std::string TableMarkdown(const BenchTable& t) {
  std::string out = "| method |";
  for (const auto& task : t.tasks) out += " " + task + " |";
  out += " avg |\n|---|";
  for (size_t i = 0; i <= t.tasks.size(); ++i) out += "---|";
  out += "\n";
  for (size_t m = 0; m < t.methods.size(); ++m) {
    out += "| " + t.methods[m] + " |";
    double sum = 0;
    int counted = 0;
    for (const auto& [k, n] : t.cells[m]) {
      if (n == 0) {
        out += " – |";
        continue;
      }
      const auto [lo, hi] = WilsonInterval(k, n);
      out += fmt::format(" {:.0f} ({}/{}, {:.0f}–{:.0f}) |", 100.0 * k / n, k, n, 100 * lo, 100 * hi);
      sum += 100.0 * k / n;
      ++counted;
    }
    out += counted ? fmt::format(" {:.1f} |\n", sum / counted) : " – |\n";
  }
  return out + "\nEach cell: success % (successes/runs, Wilson 95 % interval); avg: mean over the tasks run.\n";
}

std::string FailureCausesMarkdown(const std::vector<nlohmann::json>& records) {
  std::map<std::string, bool> last;
  std::map<std::string, std::string> cause_of;
  for (const auto& r : records) {
    const std::string key = fmt::format("{}|{}|{}", r.value("method", ""), r.value("task", ""),
                                        r.value("seed", uint64_t{0}));
    last[key] = r.value("success", false);
    cause_of[key] = r.value("failure_cause", std::string("unknown"));
  }
  std::map<std::string, std::map<std::string, int>> counts;  // method -> cause -> cells
  for (const auto& [key, ok] : last) {
    if (!ok) counts[key.substr(0, key.find('|'))][cause_of[key]]++;
  }
  if (counts.empty()) return "No cell failed.\n";
  std::string out = "| method | failure cause | cells |\n|---|---|---|\n";
  for (const auto& [method, causes] : counts) {
    for (const auto& [cause, n] : causes) out += fmt::format("| {} | {} | {} |\n", method, cause, n);
  }
  return out;
}

std::string TableCsv(const BenchTable& t) {
  std::string out = "method,task,successes,runs,success,wilson_low,wilson_high\n";
  for (size_t m = 0; m < t.methods.size(); ++m) {
    for (size_t k = 0; k < t.tasks.size(); ++k) {
      const auto [ok, n] = t.cells[m][k];
      if (n == 0) continue;
      const auto [lo, hi] = WilsonInterval(ok, n);
      out += fmt::format("{},{},{},{},{:.4f},{:.4f},{:.4f}\n", t.methods[m], t.tasks[k], ok, n,
                         static_cast<double>(ok) / n, lo, hi);
    }
  }
  return out;
}

}  // namespace replan
