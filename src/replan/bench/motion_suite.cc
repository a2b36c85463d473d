#include "replan/bench/motion_suite.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <type_traits>

#include "replan/bench/motion_world.h"
#include "replan/common/error.h"
#include "replan/common/jsonl.h"
#include "replan/sim/renderer.h"
#include "replan/sim/world.h"

namespace replan {

bool SuiteRecord::chain_success() const {
  if (!task_success || steps.empty()) return false;
  return std::all_of(steps.begin(), steps.end(),
                     [](const SuiteStepRecord& s) { return s.run && s.success; });
}

nlohmann::json ToJson(const SuiteRecord& record) {
  nlohmann::json steps = nlohmann::json::array();
  for (const SuiteStepRecord& s : record.steps) {
    steps.push_back({{"name", s.name},
                     {"run", s.run},
                     {"success", s.success},
                     {"reason", s.reason},
                     {"control_steps", s.control_steps},
                     {"wall_time_s", s.wall_time_s},
                     {"sim_time_s", s.sim_time_s}});
    if (!s.attempt_steps.empty()) {
      steps.back()["attempt_steps"] = s.attempt_steps;
      steps.back()["primary_costs"] = s.primary_costs;
      steps.back()["total_costs"] = s.total_costs;
    }
    if (s.primary_after_retract >= 0) {
      steps.back()["primary_after_retract"] = s.primary_after_retract;
    }
  }
  return {{"task", record.task},
          {"seed", record.seed},
          {"steps", steps},
          {"task_success", record.task_success},
          {"chain_success", record.chain_success()},
          {"wall_time_s", record.wall_time_s}};
}

namespace {

// Reads the fields of one record, stopping at the first one missing or of another type; `error`
// then names it.
class FieldReader {
 public:
  explicit FieldReader(std::string* error) : error_(error) {}
  bool ok() const { return ok_; }

  // The member `key` of `j` when it passes `is_type`, else null (and the reader fails).
  const nlohmann::json* Get(const nlohmann::json& j, const char* key,
                            bool (*is_type)(const nlohmann::json&), const char* type) {
    if (!ok_) return nullptr;
    if (!j.is_object() || !j.contains(key)) return Fail(fmt::format("missing field '{}'", key));
    const nlohmann::json& v = j.at(key);
    if (!is_type(v)) return Fail(fmt::format("field '{}' is not {}", key, type));
    return &v;
  }
  void Read(const nlohmann::json& j, const char* key, std::string* out) {
    if (auto* v = Get(j, key, JsonIsString, "a string")) *out = v->get<std::string>();
  }
  void Read(const nlohmann::json& j, const char* key, bool* out) {
    if (auto* v = Get(j, key, JsonIsBool, "true or false")) *out = v->get<bool>();
  }
  void Read(const nlohmann::json& j, const char* key, double* out) {
    if (auto* v = Get(j, key, JsonIsNumber, "a number")) *out = v->get<double>();
  }
  void Read(const nlohmann::json& j, const char* key, uint64_t* out) {
    if (auto* v = Get(j, key, JsonIsCount, "a whole number >= 0")) *out = v->get<uint64_t>();
  }
  void Read(const nlohmann::json& j, const char* key, std::vector<double>* out) {
    ReadList(j, key, out, JsonIsNumber, "numbers");
  }
  void Read(const nlohmann::json& j, const char* key, std::vector<int>* out) {
    ReadList(j, key, out, JsonIsCount, "whole numbers >= 0");
  }
  void Read(const nlohmann::json& j, const char* key, int* out) {
    const nlohmann::json* v = Get(j, key, JsonIsCount, "a whole number >= 0");
    if (v && v->get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int>::max())) {
      v = Fail(fmt::format("field '{}' is out of range", key));
    }
    if (v) *out = v->get<int>();
  }

 private:
  template <typename T>
  void ReadList(const nlohmann::json& j, const char* key, std::vector<T>* out,
                bool (*is_type)(const nlohmann::json&), const char* type) {
    const nlohmann::json* v = Get(j, key, JsonIsArray, "a list");
    if (!v) return;
    out->clear();
    for (const auto& item : *v) {
      if (!is_type(item) || (std::is_same_v<T, int> && item.get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int>::max()))) {
        Fail(fmt::format("field '{}' is not a list of {}", key, type));
        return;
      }
      out->push_back(item.get<T>());
    }
  }
  const nlohmann::json* Fail(std::string message) {
    ok_ = false;
    if (error_) *error_ = std::move(message);
    return nullptr;
  }
  std::string* error_;
  bool ok_ = true;
};

// `x` to `digits` significant digits: enough to judge progress, a third of the text. A cost that
// is not finite (a diverged World) is written as -1, which no cost can be.
double RoundSignificant(double x, int digits) {
  if (!std::isfinite(x)) return -1;
  if (x == 0) return x;
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(x)))));
  return std::round(x * scale) / scale;
}

}  // namespace

std::optional<SuiteRecord> ParseSuiteRecord(const nlohmann::json& json, std::string* error) {
  FieldReader f(error);
  SuiteRecord r;
  f.Read(json, "task", &r.task);
  f.Read(json, "seed", &r.seed);
  f.Read(json, "task_success", &r.task_success);
  f.Read(json, "wall_time_s", &r.wall_time_s);
  const nlohmann::json* steps = f.Get(json, "steps", JsonIsArray, "a list");
  if (!f.ok()) return std::nullopt;
  for (const auto& s : *steps) {
    SuiteStepRecord step;
    f.Read(s, "name", &step.name);
    f.Read(s, "run", &step.run);
    f.Read(s, "success", &step.success);
    f.Read(s, "reason", &step.reason);
    f.Read(s, "control_steps", &step.control_steps);
    f.Read(s, "wall_time_s", &step.wall_time_s);
    if (s.is_object() && s.contains("sim_time_s")) f.Read(s, "sim_time_s", &step.sim_time_s);
    if (s.is_object() && s.contains("attempt_steps")) {
      f.Read(s, "attempt_steps", &step.attempt_steps);
      f.Read(s, "primary_costs", &step.primary_costs);
      f.Read(s, "total_costs", &step.total_costs);
    }
    if (s.is_object() && s.contains("primary_after_retract")) {
      f.Read(s, "primary_after_retract", &step.primary_after_retract);
    }
    if (!f.ok()) return std::nullopt;
    r.steps.push_back(std::move(step));
  }
  return r;
}

SuiteRecord SuiteRecordFromJson(const nlohmann::json& json) {
  std::string error;
  std::optional<SuiteRecord> r = ParseSuiteRecord(json, &error);
  if (!r) throw InputError("suite record: " + error);
  return std::move(*r);
}

std::vector<SuiteRecord> ReadSuiteRecords(const std::filesystem::path& file) {
  std::vector<SuiteRecord> records;
  // A line that is not a suite record (a field missing or of another type) is left out: that
  // seed runs again.
  ForEachJsonLine(file, [&](const nlohmann::json& j, int) {
    if (auto r = ParseSuiteRecord(j)) records.push_back(std::move(*r));
  });
  return records;
}

void AppendSuiteRecord(const std::filesystem::path& file, const SuiteRecord& record) {
  try {
    AppendJsonLine(file, ToJson(record));
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

bool HasSuiteRecord(const std::vector<SuiteRecord>& records, const std::string& task,
                    uint64_t seed) {
  return std::any_of(records.begin(), records.end(),
                     [&](const SuiteRecord& r) { return r.task == task && r.seed == seed; });
}

std::vector<uint64_t> PendingSuiteSeeds(const std::vector<SuiteRecord>& records,
                                        const std::string& task, int seeds, int first) {
  std::vector<uint64_t> pending;
  for (int seed = first; seed < seeds; ++seed) {
    if (!HasSuiteRecord(records, task, seed)) pending.push_back(seed);
  }
  return pending;
}

std::vector<SuiteRecord> LatestSuiteRecords(const std::vector<SuiteRecord>& records,
                                            const std::string& task, int seeds, int first) {
  std::vector<const SuiteRecord*> latest(std::max(0, seeds - first), nullptr);
  for (const SuiteRecord& r : records) {
    if (r.task != task || r.seed < static_cast<uint64_t>(first) ||
        r.seed >= static_cast<uint64_t>(seeds)) {
      continue;
    }
    latest[r.seed - first] = &r;
  }
  std::vector<SuiteRecord> out;
  for (const SuiteRecord* r : latest) {
    if (r) out.push_back(*r);
  }
  return out;
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string FormatSuiteTable(const std::vector<SuiteRecord>& records) {
  struct Row {
    std::string task, step;
    int runs = 0, successes = 0;
    std::vector<double> steps, wall;
    double sim_s = 0, timed_wall_s = 0;  // sums over the runs that recorded simulated time
  };
  std::vector<Row> rows;
  std::vector<std::string> tasks;
  std::map<std::string, std::pair<int, int>> chains;  // task -> (successes, seeds)
  double total_s = 0;
  for (const SuiteRecord& r : records) {
    if (std::find(tasks.begin(), tasks.end(), r.task) == tasks.end()) tasks.push_back(r.task);
    auto& chain = chains[r.task];
    chain.first += r.chain_success() ? 1 : 0;
    chain.second += 1;
    total_s += r.wall_time_s;
    for (size_t i = 0; i < r.steps.size(); ++i) {
      const SuiteStepRecord& s = r.steps[i];
      auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& row) {
        return row.task == r.task && row.step == s.name;
      });
      if (it == rows.end()) {
        // Keep a task's rows together, in step order.
        auto last = std::find_if(rows.rbegin(), rows.rend(),
                                 [&](const Row& row) { return row.task == r.task; });
        const auto at = last == rows.rend() ? rows.end() : last.base();
        it = rows.insert(at, Row{r.task, s.name, 0, 0, {}, {}, 0, 0});
      }
      if (!s.run) continue;
      it->runs += 1;
      it->successes += s.success ? 1 : 0;
      it->steps.push_back(s.control_steps);
      it->wall.push_back(s.wall_time_s);
      if (s.sim_time_s > 0) {
        it->sim_s += s.sim_time_s;
        it->timed_wall_s += s.wall_time_s;
      }
    }
  }
  std::string out =
      "| task | primitive | success | median control steps | median wall time (s) | real-time "
      "factor |\n"
      "|---|---|---|---|---|---|\n";
  for (const Row& row : rows) {
    if (row.runs == 0) {
      out += fmt::format("| {} | {} | not run | – | – | – |\n", row.task, row.step);
      continue;
    }
    const std::string factor =
        row.timed_wall_s > 0 ? fmt::format("{:.2f}", row.sim_s / row.timed_wall_s) : "–";
    out += fmt::format("| {} | {} | {}/{} ({:.0f} %) | {:.0f} | {:.1f} | {} |\n", row.task,
                       row.step, row.successes, row.runs, 100.0 * row.successes / row.runs,
                       Median(row.steps), Median(row.wall), factor);
  }
  out += "\n| task | chained end to end |\n|---|---|\n";
  for (const std::string& task : tasks) {
    out += fmt::format("| {} | {}/{} |\n", task, chains[task].first, chains[task].second);
  }
  out += fmt::format("\nTotal wall time: {:.0f} s ({:.1f} min) over {} task seeds.\n", total_s,
                     total_s / 60, records.size());
  return out;
}

SuiteRecord RunSuiteSeed(const Task& task, const Solution& solution, uint64_t seed,
                         MotionSettings settings, const SuiteProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  settings.sampling.seed = seed;
  MotionWorld setup(task, seed, settings);
  World& world = setup.world();
  TaskInstance& instance = *setup.instance();
  MotionController& controller = setup.controller();
  SuiteRecord record;
  record.task = task.id;
  record.seed = seed;
  bool failed = false;
  for (size_t i = 0; i < solution.steps.size(); ++i) {
    const SolutionStep& step = solution.steps[i];
    SuiteStepRecord s;
    s.name = step.name;
    if (!failed) {
      const std::string program =
          ResolvePlaceholders(step, solution.file, instance.Objects(), task);
      ProgressFn on_step;
      if (progress) {
        on_step = [&](const MotionProgress& p) {
          progress(SuiteProgress{&task.id, seed, static_cast<int>(i),
                                 static_cast<int>(solution.steps.size()), &step.name, p});
        };
      }
      const MotionResult result = controller.Run(program, on_step);
      if (result.reason == MotionReason::kInvalidProgram) {
        throw InputError(fmt::format("{}:{}: step '{}': {}", solution.file, step.line, step.name,
                                     result.detail));
      }
      s.run = true;
      s.success = result.success;
      s.reason = MotionReasonName(result.reason);
      s.control_steps = result.control_steps;
      s.wall_time_s = result.wall_time_s;
      s.sim_time_s = result.total_sim_time_s;
      s.attempt_steps = result.attempt_steps;
      if (const TermReport* primary = result.primary_term(); primary && result.retracted) {
        s.primary_after_retract = RoundSignificant(primary->after_retract_cost, 4);
      }
      for (const CostSample& c : result.step_costs) {
        s.primary_costs.push_back(RoundSignificant(c.primary, 4));
        s.total_costs.push_back(RoundSignificant(c.total, 4));
      }
      failed = !result.success;
    }
    record.steps.push_back(std::move(s));
  }
  std::unique_ptr<Renderer> renderer;
  if (task.success.needs_renderer()) {
    renderer = std::make_unique<Renderer>(world.model(), kSuiteRenderWidth, kSuiteRenderHeight);
  }
  record.task_success = instance.Succeeded(renderer.get());
  record.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return record;
}

}  // namespace replan
