#include "replan/harness/results_page.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include "replan/harness/bench_runner.h"
#include "replan/harness/run_page.h"

extern char** environ;

namespace replan {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A gnuplot single-quoted string: a quote inside is doubled.
std::string GnuplotQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Runs gnuplot on `script`; its messages go to `log`. Returns "" or what went wrong.
std::string RunGnuplot(const fs::path& script, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::string program = "gnuplot", path = script.string();
  char* argv[] = {program.data(), path.data(), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    return fmt::format("cannot run gnuplot ({}); install the Debian package gnuplot-nox to get the "
                       "plots", std::strerror(rc));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    return "gnuplot is not installed; install the Debian package gnuplot-nox to get the plots";
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return fmt::format("gnuplot failed on {} (see {})", script.string(), log.string());
  }
  return "";
}

std::string Escape(const std::string& text) { return HtmlEscape(text); }

// A link from the page in `from` to `target`, relative where possible.
std::string RelativeLink(const fs::path& target, const fs::path& from) {
  std::error_code ec;
  const fs::path rel = fs::relative(target, from, ec);
  return ec || rel.empty() ? fs::absolute(target).string() : rel.generic_string();
}

constexpr const char* kStyle = R"(body{font:15px/1.45 sans-serif;max-width:1200px;margin:2em auto;color:#222}
table{border-collapse:collapse;margin:.6em 0}td,th{border:1px solid #ccc;padding:.25em .5em;text-align:left;vertical-align:top}
td.rate{min-width:6em}.big{font-size:1.15em;font-weight:600}.small{color:#666;font-size:.85em}
tr.published td{color:#666;font-size:.9em;background:#f6f6f9}
a.seed{display:inline-block;min-width:1.3em;text-align:center;margin:1px;border-radius:3px;text-decoration:none;font-size:.8em}
a.ok{background:#d5efd9;color:#17622a}a.bad{background:#f6d6d6;color:#a01818}
img{max-width:min(100%,960px);border:1px solid #ddd}pre{background:#f4f4f8;padding:.6em;overflow-x:auto})";

}  // namespace

fs::path RunFolderOf(const json& record, const fs::path& results) {
  const fs::path dir = record.value("run_dir", std::string());
  std::error_code ec;
  if (!dir.empty() && fs::is_directory(dir, ec)) return dir;
  return results / "runs" / dir.filename();
}

void FillFromTraces(std::vector<json>& records, const fs::path& results) {
  for (auto& r : records) {
    if (r.contains("motion_time_s")) continue;
    const fs::path dir = RunFolderOf(r, results);
    std::error_code ec;
    if (!fs::exists(dir / "trace.jsonl", ec)) continue;
    const BenchCell cell{r.value("task", ""), r.value("method", ""), r.value("seed", uint64_t{0})};
    const json fresh = CellRecord(cell, dir, r.value("exit_code", 0), r.value("stop_reason", "") == "cell timeout",
                                  r.value("wall_s", 0.0));
    for (const auto& [key, value] : fresh.items()) {
      if (!r.contains(key)) r[key] = value;
    }
  }
}

std::string GnuplotScript(const std::string& kind, const fs::path& data, const fs::path& output,
                          const std::string& terminal, const std::vector<std::string>& series) {
  std::string s = terminal == "svg"
                      ? "set terminal svg size 960,420 dynamic font 'sans,12' background '#ffffff'\n"
                      : "set terminal pngcairo size 960,420 font 'sans,10' background '#ffffff'\n";
  s += "set output " + GnuplotQuoted(output.string()) + "\n";
  s += "set datafile separator '\\t'\nset key outside right top noenhanced\nset grid ytics\n"
       "set style fill solid 0.85 border -1\nset xtics noenhanced\n";
  const std::string file = GnuplotQuoted(data.string());
  std::string plot = "plot ";
  if (kind == "success") {
    // Boxes side by side around each task's position, each with its interval as an error bar.
    const double width = 0.8 / std::max<size_t>(1, series.size());
    s += fmt::format("set yrange [0:105]\nset xrange [-0.6:*]\nset offsets 0, 0.6, 0, 0\nset boxwidth {:.3f} absolute\n"
                     "set ylabel 'success (%), Wilson 95 % interval'\n", width);
    plot += file + " using 0:(NaN):xtic(1) notitle";
    for (size_t i = 0; i < series.size(); ++i) {
      const size_t c = 2 + 3 * i;
      const double offset = (static_cast<double>(i) - (series.size() - 1) / 2.0) * width;
      plot += fmt::format(", '' using ($0{:+.3f}):{} with boxes lc {} title {}", offset, c, i + 1,
                          GnuplotQuoted(series[i]));
      plot += fmt::format(", '' using ($0{:+.3f}):{}:{}:{} with yerrorbars lc rgb '#333333' pt 0 ps 0 notitle", offset,
                          c, c + 1, c + 2);
    }
  } else {
    s += "set style data histogram\nset style histogram rowstacked\nset yrange [0:*]\n"
         "set ylabel 'wall time per run (s)'\n";
    for (size_t i = 0; i < series.size(); ++i) {
      plot += fmt::format("{}{} using {}{} title {}", i ? ", " : "", i ? "''" : file, 2 + i,
                          i ? "" : ":xtic(1)", GnuplotQuoted(series[i]));
    }
  }
  return s + plot + "\n";
}

ResultsPageOutput WriteResultsPage(const fs::path& results, const std::vector<json>& records,
                                   const PublishedFigures& published) {
  ResultsPageOutput out;
  const std::string name = fs::weakly_canonical(fs::absolute(results)).filename().string();
  const auto latest = LatestRecords(records);
  const BenchTable table = Tabulate(latest);
  const auto stats = CellStatistics(latest);

  // Run pages for runs that have a trace but no page (e.g. merged from a cluster's shards).
  for (const auto& r : latest) {
    const fs::path dir = RunFolderOf(r, results);
    std::error_code ec;
    if (fs::exists(dir / "trace.jsonl", ec) && !fs::exists(dir / "report.html", ec)) {
      try {
        WriteRunPage(dir);
      } catch (const std::exception& e) {
        out.warnings.push_back(fmt::format("no page for {}: {}", dir.string(), e.what()));
      }
    }
  }

  // Plot data: success with intervals per task (and over all tasks) and method; time parts per method.
  const fs::path plots = results / "plots";
  fs::create_directories(plots);
  {
    std::ofstream data(plots / "success.tsv");
    data << "# task";
    for (const auto& m : table.methods) data << "\t" << m << "\tlow\thigh";
    data << "\n";
    for (size_t k = 0; k <= table.tasks.size(); ++k) {
      data << (k < table.tasks.size() ? table.tasks[k] : std::string("all"));
      for (size_t m = 0; m < table.methods.size(); ++m) {
        int ok = 0, n = 0;
        if (k < table.tasks.size()) {
          std::tie(ok, n) = table.cells[m][k];
        } else {
          for (const auto& [a, b] : table.cells[m]) ok += a, n += b;
        }
        if (n == 0) {
          data << "\tNaN\tNaN\tNaN";
          continue;
        }
        const auto [lo, hi] = WilsonInterval(ok, n);
        data << fmt::format("\t{:.2f}\t{:.2f}\t{:.2f}", 100.0 * ok / n, 100 * lo, 100 * hi);
      }
      data << "\n";
    }
  }
  const std::vector<std::string> parts = {"motion", "observing", "role calls", "other"};
  {
    std::ofstream data(plots / "time.tsv");
    data << "# method\tmotion\tobserving\trole calls\tother\n";
    for (const auto& method : table.methods) {
      double motion = 0, observe = 0, role = 0, wall = 0;
      int runs = 0;
      for (const auto& c : stats) {
        if (c.method != method) continue;
        motion += c.motion_s * c.runs, observe += c.observe_s * c.runs, role += c.role_s * c.runs;
        wall += c.wall_s * c.runs, runs += c.runs;
      }
      if (runs == 0) continue;
      const double other = std::max(0.0, wall - motion - observe - role);
      data << fmt::format("{}\t{:.2f}\t{:.2f}\t{:.2f}\t{:.2f}\n", method, motion / runs, observe / runs,
                          role / runs, other / runs);
    }
  }
  bool drawn = true;
  for (const std::string kind : {"success", "time"}) {
    for (const auto& [terminal, ext] : {std::pair<std::string, std::string>{"svg", "svg"}, {"pngcairo", "png"}}) {
      const fs::path image = plots / (kind + "." + ext);
      const fs::path script = plots / (kind + "." + ext + ".gp");
      std::ofstream(script) << GnuplotScript(kind, plots / (kind + ".tsv"), image, terminal,
                                             kind == "success" ? table.methods : parts);
      if (!drawn) continue;
      const std::string error = RunGnuplot(script, plots / "gnuplot.log");
      if (!error.empty()) {
        out.warnings.push_back(error);
        drawn = false;
        continue;
      }
      out.plots.push_back(image);
    }
  }

  // The page.
  std::map<std::string, std::vector<json>> runs_of;  // method|task -> records
  for (const auto& r : latest) runs_of[r.value("method", "") + "|" + r.value("task", "")].push_back(r);
  std::string html = "<table><tr><th>method</th>";
  for (const auto& t : table.tasks) html += "<th>" + Escape(t) + "</th>";
  html += "<th>avg</th></tr>\n";
  for (size_t m = 0; m < table.methods.size(); ++m) {
    const std::string& method = table.methods[m];
    html += "<tr><th>" + Escape(method) + "</th>";
    double sum = 0;
    int counted = 0;
    for (size_t k = 0; k < table.tasks.size(); ++k) {
      const auto [ok, n] = table.cells[m][k];
      if (n == 0) {
        html += "<td>–</td>";
        continue;
      }
      const auto [lo, hi] = WilsonInterval(ok, n);
      sum += 100.0 * ok / n;
      ++counted;
      auto cell_runs = runs_of[method + "|" + table.tasks[k]];
      std::sort(cell_runs.begin(), cell_runs.end(), [](const json& a, const json& b) {
        return a.value("seed", uint64_t{0}) < b.value("seed", uint64_t{0});
      });
      std::string seeds;
      for (const auto& r : cell_runs) {
        const bool success = r.value("success", false);
        const fs::path page = RunFolderOf(r, results) / "report.html";
        seeds += fmt::format("<a class=\"seed {}\" href=\"{}\" title=\"seed {}: {}\">{}</a>", success ? "ok" : "bad",
                             Escape(RelativeLink(page, results)), r.value("seed", uint64_t{0}),
                             Escape(success ? std::string("success") : r.value("failure_cause", std::string("failed"))),
                             r.value("seed", uint64_t{0}));
      }
      html += fmt::format("<td class=\"rate\"><span class=\"big\">{:.0f} %</span><br><span class=\"small\">{}/{}, "
                          "{:.0f}–{:.0f} %</span><br>{}</td>",
                          100.0 * ok / n, ok, n, 100 * lo, 100 * hi, seeds);
    }
    html += counted ? fmt::format("<td class=\"big\">{:.1f} %</td></tr>\n", sum / counted) : "<td>–</td></tr>\n";
    const auto row = PublishedRowOf(published, method, table.tasks);
    if (!row) continue;
    html += "<tr class=\"published\"><td>↳ published</td>";
    for (const auto& v : row->values) html += v ? fmt::format("<td>{:.0f} %</td>", *v) : std::string("<td>–</td>");
    html += row->mean ? fmt::format("<td>{:.1f} %</td></tr>\n", *row->mean) : std::string("<td>–</td></tr>\n");
  }
  html += "</table>\n<p class=\"small\">Each cell: success by the task's predicate, successes/runs and the "
          "Wilson 95 % interval; each small square is one seed's run page (green: success). avg: mean "
          "over the tasks run.</p>\n";
  std::string figures;
  for (const auto& p : out.plots) {
    if (p.extension() == ".svg") {
      figures += fmt::format("<p><img src=\"{}\" alt=\"{}\"></p>\n", Escape(RelativeLink(p, results)),
                             p.stem() == "success" ? "success per method and task" : "where the wall time goes");
    }
  }
  if (figures.empty() && !out.warnings.empty()) {
    figures = "<p class=\"small\">No plots: " + Escape(out.warnings.front()) + "</p>\n";
  }
  std::string stats_rows;
  for (const auto& c : stats) {
    stats_rows += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.1f}</td><td>{:.0f}</td><td>{:.2f}</td><td>{:.1f}</td>"
        "<td>{:.1f}</td><td>{:.1f}</td><td>{:.0f}</td><td>{:.0f}</td><td>{:.0f}</td><td>{:.1f}</td></tr>\n",
        Escape(c.method), Escape(c.task), c.runs, c.role_calls, c.tokens, c.cost_usd, c.motion_calls, c.replans,
        c.sim_s, c.wall_s, c.motion_s, c.observe_s, c.role_s);
  }
  std::string causes;
  for (const auto& [method, by_cause] : FailureCauseCounts(latest)) {
    for (const auto& [cause, n] : by_cause) {
      causes += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", Escape(method), Escape(cause), n);
    }
  }
  std::string config;
  if (std::ifstream in(results / "config.json"); in) {
    const json c = json::parse(in, nullptr, false);
    if (!c.is_discarded()) config = "<details><summary>configuration</summary><pre>" + Escape(c.dump(2)) + "</pre></details>\n";
  }
  const std::string page = fmt::format(
      "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>replan results — {}</title><style>{}</style>"
      "</head>\n<body>\n<h1>Results: {}</h1>\n<p class=\"small\">{} runs; tables also in table.md and table.csv.</p>\n"
      "{}<h2>Success</h2>\n{}{}<h2>Failed runs by cause</h2>\n{}<h2>What each cell cost</h2>\n"
      "<table><tr><th>method</th><th>task</th><th>runs</th><th>role calls</th><th>tokens</th><th>cost $</th>"
      "<th>motion calls</th><th>replans</th><th>sim s</th><th>wall s</th><th>motion s</th><th>observing s</th>"
      "<th>role s</th></tr>\n{}</table>\n<p class=\"small\">Means per run, except cost (the cell's total).</p>\n"
      "</body></html>\n",
      Escape(name), kStyle, Escape(name), latest.size(), config,
      html, figures,
      causes.empty() ? std::string("<p>No run failed.</p>\n")
                     : "<table><tr><th>method</th><th>cause</th><th>runs</th></tr>\n" + causes + "</table>\n",
      stats_rows);
  out.index = results / "index.html";
  std::ofstream(out.index) << page;
  return out;
}

}  // namespace replan
