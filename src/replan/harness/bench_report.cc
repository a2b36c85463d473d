#include "replan/harness/bench_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>

#include "replan/agent/replan_loop.h"
#include "replan/common/error.h"
#include "replan/common/search_path.h"
#include "replan/common/strings.h"

namespace replan {

namespace {

std::string CellKey(const nlohmann::json& r) {
  return fmt::format("{}|{}|{}", r.value("method", ""), r.value("task", ""), r.value("seed", uint64_t{0}));
}

double Number(const nlohmann::json& r, const char* key) {
  return r.contains(key) && r[key].is_number() ? r[key].get<double>() : 0.0;
}

}  // namespace

std::vector<nlohmann::json> LatestRecords(const std::vector<nlohmann::json>& records) {
  std::vector<nlohmann::json> out;
  std::map<std::string, size_t> slot;
  for (const auto& r : records) {
    const auto [it, fresh] = slot.emplace(CellKey(r), out.size());
    if (fresh) {
      out.push_back(r);
    } else {
      out[it->second] = r;
    }
  }
  return out;
}

PublishedFigures LoadPublishedFigures(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError("cannot read the published figures '" + csv.string() + "'");
  PublishedFigures out;
  int line_no = 0;
  bool header_seen = false;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const auto fields = SplitCommaList(line);
    if (!header_seen) {
      if (fields != std::vector<std::string>{"method", "task", "success_percent"}) {
        throw InputError(fmt::format("{}:{}: the header must be 'method,task,success_percent'",
                                     csv.string(), line_no));
      }
      header_seen = true;
      continue;
    }
    char* end = nullptr;
    const double pct = fields.size() == 3 ? std::strtod(fields[2].c_str(), &end) : -1;
    if (fields.size() != 3 || end == fields[2].c_str() || *end != '\0' || !(pct >= 0 && pct <= 100)) {
      throw InputError(fmt::format("{}:{}: expected 'method,task,success_percent' with a percentage "
                                   "in 0..100, got '{}'",
                                   csv.string(), line_no, line));
    }
    out[fields[0]][fields[1]] = pct;
  }
  return out;
}

PublishedFigures DefaultPublishedFigures() {
  for (const auto& dir : SearchPath("REPLAN_TASKS", "tasks/rc")) {
    if (std::filesystem::exists(dir / "published.csv")) return LoadPublishedFigures(dir / "published.csv");
  }
  return {};
}

std::pair<double, double> WilsonInterval(int k, int n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959964, p = static_cast<double>(k) / n;
  const double denom = 1 + z * z / n;
  const double centre = (p + z * z / (2 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::optional<PublishedRow> PublishedRowOf(const PublishedFigures& published, const std::string& method,
                                           const std::vector<std::string>& tasks) {
  const auto it = published.find(method);
  if (it == published.end()) return std::nullopt;
  PublishedRow row;
  double sum = 0;
  int count = 0;
  for (const auto& task : tasks) {
    const auto v = it->second.find(task);
    row.values.push_back(v == it->second.end() ? std::nullopt : std::optional<double>(v->second));
    if (v != it->second.end()) sum += v->second, ++count;
  }
  if (count) row.mean = sum / count;
  return row;
}

BenchTable Tabulate(const std::vector<nlohmann::json>& records) {
  BenchTable t;
  auto index = [](std::vector<std::string>& list, const std::string& name) {
    auto it = std::find(list.begin(), list.end(), name);
    if (it != list.end()) return static_cast<size_t>(it - list.begin());
    list.push_back(name);
    return list.size() - 1;
  };
  const auto latest = LatestRecords(records);
  for (const auto& r : latest) {
    index(t.tasks, r.value("task", ""));
    index(t.methods, r.value("method", ""));
  }
  // The paper's row order for the known methods (the full loop, its ablations, the baseline);
  // any other after them, as first seen.
  std::map<std::string, int> rank;
  for (const auto& name : t.methods) {
    try {
      rank[name] = static_cast<int>(ParseMethod(name));
    } catch (const std::exception&) {
      rank[name] = 1000;
    }
  }
  std::stable_sort(t.methods.begin(), t.methods.end(),
                   [&](const std::string& a, const std::string& b) { return rank[a] < rank[b]; });
  // Tasks in natural order (x2 before x10), whatever order the records files were read in.
  auto natural = [](const std::string& a, const std::string& b) {
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
      if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
        size_t ie = i, je = j;
        while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
        while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
        const std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
        if (na.size() != nb.size()) return na.size() < nb.size();
        if (na != nb) return na < nb;
        i = ie, j = je;
      } else {
        if (a[i] != b[j]) return a[i] < b[j];
        ++i, ++j;
      }
    }
    return a.size() - i < b.size() - j;
  };
  std::stable_sort(t.tasks.begin(), t.tasks.end(), natural);
  t.cells.assign(t.methods.size(), std::vector<std::pair<int, int>>(t.tasks.size(), {0, 0}));
  for (const auto& r : latest) {
    auto& cell = t.cells[index(t.methods, r.value("method", ""))][index(t.tasks, r.value("task", ""))];
    cell.first += r.value("success", false);
    cell.second += 1;
  }
  return t;
}

std::string TableMarkdown(const BenchTable& t, const PublishedFigures& published) {
  std::string out = "| method |";
  for (const auto& task : t.tasks) out += " " + task + " |";
  out += " avg |\n|---|";
  for (size_t i = 0; i <= t.tasks.size(); ++i) out += "---|";
  out += "\n";
  bool any_published = false;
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
    const auto row = PublishedRowOf(published, t.methods[m], t.tasks);
    if (!row) continue;
    any_published = true;
    out += "| ↳ published |";
    for (const auto& v : row->values) out += v ? fmt::format(" {:.0f} |", *v) : std::string(" – |");
    out += row->mean ? fmt::format(" {:.1f} |\n", *row->mean) : std::string(" – |\n");
  }
  out += "\nEach cell: success % (successes/runs, Wilson 95 % interval); avg: mean over the tasks run.\n";
  if (any_published) out += "↳ published: the published success % of the same method and task (avg over those given).\n";
  return out;
}

std::map<std::string, std::map<std::string, int>> FailureCauseCounts(const std::vector<nlohmann::json>& records) {
  std::map<std::string, std::map<std::string, int>> counts;  // method -> cause -> cells
  for (const auto& r : LatestRecords(records)) {
    if (!r.value("success", false)) {
      counts[r.value("method", "")][r.value("failure_cause", std::string("unknown"))]++;
    }
  }
  return counts;
}

std::string FailureCausesMarkdown(const std::vector<nlohmann::json>& records) {
  const auto counts = FailureCauseCounts(records);
  if (counts.empty()) return "No cell failed.\n";
  std::string out = "| method | failure cause | cells |\n|---|---|---|\n";
  for (const auto& [method, causes] : counts) {
    for (const auto& [cause, n] : causes) out += fmt::format("| {} | {} | {} |\n", method, cause, n);
  }
  return out;
}

std::vector<CellStats> CellStatistics(const std::vector<nlohmann::json>& records) {
  std::vector<CellStats> out;
  std::map<std::string, size_t> slot;
  for (const auto& r : LatestRecords(records)) {
    const std::string method = r.value("method", ""), task = r.value("task", "");
    const auto [it, fresh] = slot.emplace(method + "|" + task, out.size());
    if (fresh) out.push_back({method, task});
    CellStats& c = out[it->second];
    c.runs += 1;
    c.role_calls += Number(r, "role_calls");
    c.tokens += Number(r, "input_tokens") + Number(r, "output_tokens");
    c.motion_calls += Number(r, "motion_calls");
    c.replans += Number(r, "replans");
    c.sim_s += Number(r, "sim_s");
    c.wall_s += Number(r, "wall_s");
    c.motion_s += Number(r, "motion_time_s");
    c.observe_s += Number(r, "observe_time_s");
    if (r.contains("roles") && r["roles"].is_object()) {
      for (const auto& [role, stats] : r["roles"].items()) c.role_s += Number(stats, "latency_s");
    }
    c.cost_usd += Number(r, "cost_usd");
  }
  for (auto& c : out) {
    for (double* mean : {&c.role_calls, &c.tokens, &c.motion_calls, &c.replans, &c.sim_s, &c.wall_s,
                         &c.motion_s, &c.observe_s, &c.role_s}) {
      *mean /= c.runs;
    }
  }
  return out;
}

std::string CellStatsMarkdown(const std::vector<CellStats>& stats) {
  std::string out =
      "| method | task | runs | role calls | tokens | cost $ | motion calls | replans | sim s | wall s "
      "| motion s | observing s | role s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : stats) {
    out += fmt::format("| {} | {} | {} | {:.1f} | {:.0f} | {:.2f} | {:.1f} | {:.1f} | {:.1f} | {:.0f} | {:.0f} | {:.0f} | {:.1f} |\n",
                       c.method, c.task, c.runs, c.role_calls, c.tokens, c.cost_usd, c.motion_calls,
                       c.replans, c.sim_s, c.wall_s, c.motion_s, c.observe_s, c.role_s);
  }
  return out + "\nMeans per run, except cost (the cell's total). Wall time is the whole cell's; motion, "
               "observing (rendering what the roles look at) and role s are parts of it.\n";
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
