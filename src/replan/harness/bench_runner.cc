#include "replan/harness/bench_runner.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "replan/common/build_info.h"
#include "replan/common/error.h"
#include "replan/common/files.h"
#include "replan/common/jsonl.h"
#include "replan/common/strings.h"

namespace replan {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// An exclusive lock on `<records>.lock` for as long as it lives: two benches writing one records
// file would both run the cells neither has recorded yet and record them twice. The kernel drops
// the lock with the process, however it ends (kill -9 included), and the cells' processes do not
// inherit it.
class RecordsLock {
 public:
  explicit RecordsLock(const fs::path& records) {
    const std::string path = records.string() + ".lock";
    fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw std::runtime_error(fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
    }
    // A bench killed a moment ago can leave the lock held a little longer by a cell process it
    // was starting (between fork and exec, until the kill reaches it): only a lock still held
    // after a few seconds is another bench's.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      if (error == EWOULDBLOCK && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      close(fd_);
      Refuse(records, path, error);
    }
  }
  ~RecordsLock() { close(fd_); }
  RecordsLock(const RecordsLock&) = delete;
  RecordsLock& operator=(const RecordsLock&) = delete;

 private:
  [[noreturn]] static void Refuse(const fs::path& records, const std::string& path, int error) {
    if (error == EWOULDBLOCK) {
      throw InputError(fmt::format("another `replan bench` is writing '{}' (it holds '{}'); wait "
                                   "for it to finish or stop it, then run this again to resume",
                                   records.string(), path));
    }
    throw std::runtime_error(fmt::format("cannot lock '{}': {}", path, std::strerror(error)));
  }

  int fd_ = -1;
};

std::string Key(const std::string& task, const std::string& method, uint64_t seed) {
  return fmt::format("{}|{}|{}", task, method, seed);
}

struct Child {
  BenchCell cell;
  pid_t pid = -1;
  fs::path run_dir;
  std::chrono::steady_clock::time_point start;
  bool timed_out = false;
};

// Starts `args` with stdout and stderr to `log`; the child dies with this process.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid > 0) return pid;
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  const int null = open("/dev/null", O_RDONLY);
  if (null >= 0) dup2(null, STDIN_FILENO);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  _exit(127);
}

}  // namespace

std::string BenchCell::Name() const {
  return fmt::format("{}-{}-s{}", fs::path(task).stem().string(), method, seed);
}

std::vector<BenchCell> BenchCells(const BenchSettings& s) {
  std::vector<BenchCell> all;
  for (const auto& task : s.tasks) {
    for (const auto& method : s.methods) {
      for (int seed = s.first_seed; seed < s.seeds; ++seed) {
        all.push_back({task, method, static_cast<uint64_t>(seed)});
      }
    }
  }
  std::vector<BenchCell> mine;
  for (size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % s.shards) == s.shard) mine.push_back(all[i]);
  }
  return mine;
}

json BenchConfig(const BenchSettings& s) {
  return {{"tasks", s.tasks},       {"methods", s.methods},   {"seeds", s.seeds},
          {"first_seed", s.first_seed}, {"llm", s.llm},       {"threads", s.threads},
          {"run_args", s.run_args}, {"cell_timeout_s", s.cell_timeout_s},
          {"commit", BuildCommit()}};
}

fs::path RecordsFile(const BenchSettings& s) {
  return s.out / (s.shards == 1 ? std::string("records.jsonl")
                                : fmt::format("records-{}of{}.jsonl", s.shard, s.shards));
}

namespace {

// What a field of a bench record must be, for the fields the tables and pages read.
struct RecordField {
  const char* key;
  const char* what;  // for the message
  bool (*ok)(const json&);
};

const RecordField kRecordFields[] = {
    {"task", "a string", JsonIsString},
    {"method", "a string", JsonIsString},
    {"seed", "a whole number >= 0", JsonIsCount},
    {"success", "true or false", JsonIsBool},
    {"agent_success", "true or false", JsonIsBool},
    {"run_dir", "a string", JsonIsString},
    {"failure_cause", "a string", JsonIsString},
    {"stop_reason", "a string", JsonIsString},
    {"exit_code", "a whole number", JsonIsInteger},
    {"roles", "an object", JsonIsObject},
    {"wall_s", "a number", JsonIsNumber},
    {"sim_s", "a number", JsonIsNumber},
    {"motion_time_s", "a number", JsonIsNumber},
    {"observe_time_s", "a number", JsonIsNumber},
    {"motion_calls", "a number", JsonIsNumber},
    {"replans", "a number", JsonIsNumber},
    {"role_calls", "a number", JsonIsNumber},
    {"input_tokens", "a number", JsonIsNumber},
    {"output_tokens", "a number", JsonIsNumber},
    {"cost_usd", "a number", JsonIsNumber},
};

// Throws InputError "<file>:<line>: field 'x' must be ..., not ..." for a record whose known
// fields have the wrong type (an edited or foreign file), so no reader meets them later.
void CheckRecordFields(const json& record, const fs::path& file, int line) {
  for (const RecordField& f : kRecordFields) {
    const auto it = record.find(f.key);
    if (it == record.end() || f.ok(*it)) continue;
    std::string shown = DumpJson(*it);
    if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
    throw InputError(fmt::format("{}:{}: record field '{}' must be {}, not {}", file.string(), line,
                                 f.key, f.what, Printable(shown)));
  }
}

}  // namespace

std::vector<json> ReadBenchRecords(const fs::path& dir) {
  std::vector<json> out;
  if (!fs::is_directory(dir)) return out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("records", 0) == 0 && e.path().extension() == ".jsonl") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    ForEachJsonLine(f, [&](const json& j, int line_no) {
      if (!j.is_object() || !j.contains("task")) return;
      CheckRecordFields(j, f, line_no);
      out.push_back(j);
    });
  }
  return out;
}

void AppendBenchRecord(const fs::path& file, const json& record) { AppendJsonLine(file, record); }

json CellRecord(const BenchCell& cell, const fs::path& run_dir, int exit_code, bool timed_out,
                double wall_s) {
  json r = {{"task", cell.task},  {"method", cell.method}, {"seed", cell.seed},
            {"success", false},   {"agent_success", false}, {"run_dir", run_dir.string()},
            {"exit_code", exit_code}, {"wall_s", wall_s}, {"sim_s", 0.0},
            {"motion_calls", 0},  {"replans", 0},         {"role_calls", 0}};
  bool judged = false, ended = false;
  std::ifstream in(run_dir / "trace.jsonl");
  double sim = 0, motion_wall = 0;
  std::string last_failure;  // the last thing that went wrong, in the trace's order
  for (std::string line; std::getline(in, line);) {
    json e = json::parse(line, nullptr, false);
    if (e.is_discarded() || !e.is_object()) continue;
    const std::string kind = e.value("event", "");
    if (kind == "no_plan") last_failure = "no plan";
    if (kind == "plan_verdict" && !e.value("accept", true)) last_failure = "plan rejected";
    if (kind == "program" && !e.value("valid", true)) last_failure = "no valid program";
    if (kind == "program_verdict" && !e.value("accept", true)) last_failure = "program rejected";
    if (kind == "motion" && e.contains("result") && !e["result"].value("success", false)) {
      last_failure = "motion failed";
    }
    if (kind == "goal_confirmation" && !e.value("accept", true)) last_failure = "goal not confirmed";
    if (kind == "motion" && e.contains("result")) {
      sim += e["result"].value("sim_time_s", 0.0);
      motion_wall += e["result"].value("wall_time_s", 0.0);
    }
    if (kind == "run_end") {
      ended = true;
      r["agent_success"] = e.value("agent_success", false);
      r["stop_reason"] = e.value("stop_reason", "");
      r["motion_calls"] = e.value("motion_calls", 0);
      r["replans"] = e.value("replans", 0);
      r["role_calls"] = e.value("model_calls", 0);
      r["roles"] = e.value("roles", json::object());
      for (const char* key : {"input_tokens", "output_tokens", "cost_usd", "observe_time_s"}) {
        if (e.contains(key)) r[key] = e[key];
      }
    }
    if (kind == "task_result") {
      judged = true;
      r["success"] = e.value("task_success", false);
    }
  }
  r["sim_s"] = sim;
  r["motion_time_s"] = motion_wall;
  if (timed_out) {
    r["stop_reason"] = "cell timeout";
  } else if (!judged) {
    r["stop_reason"] = ended ? "not judged" : fmt::format("crashed (exit {})", exit_code);
  }
  // Why a cell failed: how the run stopped, else the agent's wrong belief, else the last thing
  // that went wrong.
  std::string cause;
  if (!r["success"].get<bool>()) {
    const std::string stop = r.value("stop_reason", "");
    if (!stop.empty()) {
      cause = stop;
    } else if (r["agent_success"].get<bool>()) {
      cause = "agent believed it succeeded";
    } else {
      cause = last_failure.empty() ? "unknown" : last_failure;
    }
  }
  r["failure_cause"] = cause;
  return r;
}

void WriteBenchConfig(const BenchSettings& s) {
  fs::create_directories(s.out);
  const json config = BenchConfig(s);
  const fs::path file = s.out / "config.json";
  // Written whole under a name of its own, then linked into place: a reader sees a whole file
  // or none, and of writers racing to create it exactly one succeeds; the others compare.
  const std::string temp = WriteTemporaryBeside(file, DumpJson(config, 2) + "\n").string();
  const int linked = link(temp.c_str(), file.c_str());
  const int link_errno = errno;
  fs::remove(temp);
  if (linked == 0) return;
  if (link_errno != EEXIST) {
    throw std::runtime_error(
        fmt::format("cannot create '{}': {}", file.string(), std::strerror(link_errno)));
  }
  std::ifstream in(file);
  const json before = json::parse(in, nullptr, false);
  std::vector<std::string> differ;
  for (const auto& [key, value] : config.items()) {
    const bool absent = before.is_discarded() || !before.contains(key);
    if (absent || before[key] != value) {
      differ.push_back(fmt::format("{} was {}, now {}", key,
                                   absent ? "absent" : DumpJson(before[key]), DumpJson(value)));
    }
  }
  if (!differ.empty()) {
    throw InputError(fmt::format("{} holds a run with another configuration ({}); use another "
                                 "--out or the same settings",
                                 s.out.string(), fmt::join(differ, "; ")));
  }
}

BenchRunner::BenchRunner(BenchSettings settings) : settings_(std::move(settings)) {
  const auto& s = settings_;
  if (s.tasks.empty()) throw InputError("--tasks: give at least one task");
  if (s.methods.empty()) throw InputError("--methods: give at least one method");
  if (s.first_seed < 0 || s.first_seed >= s.seeds) {
    throw InputError(fmt::format("--first-seed {} runs no seed of --seeds {}", s.first_seed, s.seeds));
  }
  if (s.shards < 1 || s.shard < 0 || s.shard >= s.shards) {
    throw InputError(fmt::format("--shard {}/{}: the index must be in 0..{}", s.shard, s.shards,
                                 std::max(0, s.shards - 1)));
  }
  if (s.jobs < 1) throw InputError("--jobs must be at least 1");
  if (s.out.empty()) throw InputError("--out: give the results folder");
  if (s.binary.empty() || access(s.binary.c_str(), X_OK) != 0) {
    throw InputError("cannot run the replan executable '" + s.binary + "'");
  }
}

int BenchRunner::Run(const std::function<void(const BenchProgress&)>& progress,
                     const std::atomic<bool>* stop) {
  const auto& s = settings_;
  fs::create_directories(s.out / "runs");
  WriteBenchConfig(s);
  const RecordsLock lock(RecordsFile(s));
  std::set<std::string> recorded;
  for (const auto& r : ReadBenchRecords(s.out)) {
    recorded.insert(Key(r.value("task", ""), r.value("method", ""), r.value("seed", uint64_t{0})));
  }
  std::vector<BenchCell> todo;
  BenchProgress p;
  for (const auto& c : BenchCells(s)) {
    ++p.total;
    if (recorded.count(Key(c.task, c.method, c.seed))) {
      ++p.skipped;
    } else {
      todo.push_back(c);
    }
  }
  progress(p);
  std::vector<Child> running;
  size_t next = 0;
  double spent_s = 0;
  const fs::path records = RecordsFile(s);
  auto stopped = [&] { return stop && stop->load(); };
  while ((next < todo.size() && !stopped()) || !running.empty()) {
    while (!stopped() && next < todo.size() && static_cast<int>(running.size()) < s.jobs) {
      Child c;
      c.cell = todo[next++];
      c.run_dir = s.out / "runs" / c.cell.Name();
      fs::remove_all(c.run_dir);
      std::vector<std::string> args = {s.binary, "run", "--task", c.cell.task, "--method",
                                       c.cell.method, "--seed", std::to_string(c.cell.seed),
                                       "--threads", std::to_string(s.threads), "--out",
                                       c.run_dir.string(), "--quiet", "--llm", s.llm};
      args.insert(args.end(), s.run_args.begin(), s.run_args.end());
      fs::create_directories(c.run_dir);
      c.pid = Spawn(args, s.out / "runs" / (c.cell.Name() + ".log"));
      c.start = std::chrono::steady_clock::now();
      running.push_back(std::move(c));
      p.running = static_cast<int>(running.size());
      progress(p);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (size_t i = 0; i < running.size();) {
      Child& c = running[i];
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
      if (stopped()) kill(c.pid, SIGINT);
      if (wall > s.cell_timeout_s && !c.timed_out) {
        c.timed_out = true;
        kill(c.pid, SIGKILL);
      }
      int status = 0;
      if (waitpid(c.pid, &status, WNOHANG) != c.pid) {
        ++i;
        continue;
      }
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      // An interrupted cell is not recorded: a resumed run does it again.
      if (!stopped() || c.timed_out) {
        json r = CellRecord(c.cell, c.run_dir, code, c.timed_out, wall);
        AppendBenchRecord(records, r);
        ++p.done;
        if (!r.value("success", false)) ++p.failed;
        spent_s += wall;
      }
      running.erase(running.begin() + static_cast<long>(i));
      p.running = static_cast<int>(running.size());
      const size_t left = todo.size() - next + running.size();
      p.eta_s = p.done > 0 ? spent_s / p.done * left / s.jobs : 0;
      progress(p);
    }
  }
  return p.done;
}

}  // namespace replan
