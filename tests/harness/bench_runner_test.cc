// The benchmark runner with cells that end in about a second (methods whose first step fails
// without any motion), run as real `replan run` processes.
#include "replan/harness/bench_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "replan/common/error.h"
#include "replan/harness/bench_report.h"

namespace replan {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("replan_bench_" + name);
  fs::remove_all(dir);
  return dir;
}

BenchSettings Quick(const fs::path& out) {
  BenchSettings s;
  s.tasks = {"t5"};
  // l2r has no program for "find"; replan stops at its second role call. No motion either way.
  s.methods = {"l2r", "replan"};
  s.run_args = {"--max-model-calls", "1"};
  s.seeds = 3;
  s.jobs = 2;
  s.out = out;
  s.binary = REPLAN_BINARY;
  return s;
}

std::set<std::string> CellKeys(const std::vector<nlohmann::json>& records) {
  std::set<std::string> keys;
  for (const auto& r : records) {
    keys.insert(r["task"].get<std::string>() + "/" + r["method"].get<std::string>() + "/" +
                std::to_string(r["seed"].get<uint64_t>()));
  }
  return keys;
}

TEST(BenchCells, ShardsPartitionTheGrid) {
  BenchSettings s = Quick("/tmp/unused");
  s.tasks = {"t1", "t2", "t3"};
  s.seeds = 5;
  const size_t all = BenchCells(s).size();
  EXPECT_EQ(all, 3u * 2u * 5u);
  std::set<std::string> seen;
  size_t total = 0;
  s.shards = 4;
  for (s.shard = 0; s.shard < 4; ++s.shard) {
    for (const auto& c : BenchCells(s)) {
      seen.insert(c.Name());
      ++total;
    }
  }
  EXPECT_EQ(total, all);
  EXPECT_EQ(seen.size(), all);
}

TEST(BenchRecords, ATornLastLineIsSkipped) {
  const fs::path dir = FreshDir("torn");
  fs::create_directories(dir);
  AppendBenchRecord(dir / "records.jsonl", {{"task", "t1"}, {"method", "replan"}, {"seed", 0}});
  std::ofstream(dir / "records.jsonl", std::ios::app) << "{\"task\": \"t1\", \"meth";
  EXPECT_EQ(ReadBenchRecords(dir).size(), 1u);
}

TEST(BenchRecords, TheRecordAfterATornLineStartsALineOfItsOwn) {
  const fs::path dir = FreshDir("torn_append");
  fs::create_directories(dir);
  AppendBenchRecord(dir / "records.jsonl", {{"task", "t1"}, {"method", "replan"}, {"seed", 0}});
  std::ofstream(dir / "records.jsonl", std::ios::app) << "{\"task\": \"t1\", \"meth";
  AppendBenchRecord(dir / "records.jsonl", {{"task", "t1"}, {"method", "replan"}, {"seed", 1}});
  const auto records = ReadBenchRecords(dir);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1]["seed"], 1);
}

// A record whose fields have the wrong type (here a task given as a number, found by fuzzing
// the records reader) made the tables throw a JSON library type error; it is an InputError
// naming the file, the line and the field.
TEST(BenchRecords, AFieldOfTheWrongTypeIsAnErrorNamingFileLineAndField) {
  const fs::path dir = FreshDir("wrong_type");
  fs::create_directories(dir);
  std::ofstream(dir / "records.jsonl") << "{\"task\": \"t1\", \"method\": \"replan\", \"seed\": 0}\n"
                                       << "{\"task\": 5, \"method\": \"replan\"}\n";
  try {
    ReadBenchRecords(dir);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("records.jsonl:2: record field 'task' must be a string, not 5"));
  }
  for (const char* line : {"{\"task\": \"t1\", \"seed\": -1}", "{\"task\": \"t1\", \"success\": null}",
                           "{\"task\": \"t1\", \"wall_s\": \"slow\"}",
                           "{\"task\": \"t1\", \"failure_cause\": [1]}"}) {
    std::ofstream(dir / "records.jsonl") << line << "\n";
    EXPECT_THROW(ReadBenchRecords(dir), InputError) << line;
  }
  std::ofstream(dir / "records.jsonl") << "{\"task\": \"t1\", \"method\": \"replan\", \"seed\": 3, "
                                          "\"success\": true, \"wall_s\": 1.5, \"roles\": {}}\n";
  EXPECT_EQ(Tabulate(ReadBenchRecords(dir)).cells.size(), 1u);
}

TEST(BenchRunner, RecordsEachCellOnceAndResumes) {
  const fs::path dir = FreshDir("resume");
  BenchRunner runner(Quick(dir));
  EXPECT_EQ(runner.Run([](const BenchProgress&) {}), 6);
  auto records = ReadBenchRecords(dir);
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(CellKeys(records).size(), 6u);
  for (const auto& r : records) {
    EXPECT_FALSE(r["success"].get<bool>());
    EXPECT_EQ(r["failure_cause"], r["method"] == "l2r" ? "no valid program" : "model call limit")
        << r.dump();
    EXPECT_TRUE(fs::exists(fs::path(r["run_dir"].get<std::string>()) / "trace.jsonl"));
  }
  // The same command again finds every cell recorded.
  BenchProgress last;
  EXPECT_EQ(BenchRunner(Quick(dir)).Run([&](const BenchProgress& p) { last = p; }), 0);
  EXPECT_EQ(last.skipped, 6);
  EXPECT_EQ(ReadBenchRecords(dir).size(), 6u);
  const auto table = Tabulate(ReadBenchRecords(dir));
  EXPECT_EQ(table.cells.size(), 2u);
  EXPECT_EQ(table.cells[0][0], (std::pair<int, int>{0, 3}));
}

TEST(BenchRunner, ResumingWithAnotherConfigurationIsRefused) {
  const fs::path dir = FreshDir("config");
  BenchSettings s = Quick(dir);
  s.seeds = 1;
  s.methods = {"l2r"};
  BenchRunner(s).Run([](const BenchProgress&) {});
  s.threads = 2;
  try {
    BenchRunner(s).Run([](const BenchProgress&) {});
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("threads"), std::string::npos) << e.what();
  }
}

TEST(BenchRunner, ASecondBenchOnTheSameRecordsIsRefusedWhileTheFirstHoldsThem) {
  const fs::path dir = FreshDir("lock");
  BenchSettings s = Quick(dir);
  s.seeds = 1;
  s.methods = {"l2r"};
  // A running bench holds the records' lock; this one stands in for it.
  fs::create_directories(dir);
  const int fd = open((dir / "records.jsonl.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
  try {
    BenchRunner(s).Run([](const BenchProgress&) {});
    ADD_FAILURE() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("another `replan bench`"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("records.jsonl"));
  }
  EXPECT_TRUE(ReadBenchRecords(dir).empty());
  close(fd);
  // Once it is gone, the bench runs.
  EXPECT_EQ(BenchRunner(s).Run([](const BenchProgress&) {}), 1);
}

TEST(BenchRunner, AHungCellBecomesARecordedTimeout) {
  const fs::path dir = FreshDir("timeout");
  BenchSettings s = Quick(dir);
  s.tasks = {"t1"};
  s.methods = {"replan"};  // opens a door: far longer than the limit
  s.run_args = {};
  s.seeds = 1;
  s.cell_timeout_s = 1.0;
  EXPECT_EQ(BenchRunner(s).Run([](const BenchProgress&) {}), 1);
  auto records = ReadBenchRecords(dir);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["stop_reason"], "cell timeout");
  EXPECT_FALSE(records[0]["success"].get<bool>());
}

TEST(BenchRunner, KillMinus9LosesOnlyTheCellsInFlightAndDuplicatesNone) {
  const fs::path dir = FreshDir("kill");
  BenchSettings s = Quick(dir);
  s.seeds = 6;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(REPLAN_BINARY, REPLAN_BINARY, "bench", "--tasks", "t5", "--methods", "l2r,replan",
          "--seeds", "6", "--jobs", "2", "--run-args", "--max-model-calls 1", "--out", dir.c_str(),
          "--quiet", nullptr);
    _exit(127);
  }
  // Kill it once a few cells are recorded, in the middle of others.
  const auto start = std::chrono::steady_clock::now();
  while (ReadBenchRecords(dir).size() < 3 &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  const size_t before = ReadBenchRecords(dir).size();
  ASSERT_GE(before, 3u);
  ASSERT_LT(before, 12u) << "the bench finished before it was killed";
  // Resumed: every cell recorded exactly once.
  const int resumed = BenchRunner(s).Run([](const BenchProgress&) {});
  const auto records = ReadBenchRecords(dir);
  EXPECT_EQ(records.size(), 12u);
  EXPECT_EQ(CellKeys(records).size(), 12u);
  EXPECT_EQ(before + static_cast<size_t>(resumed), 12u);
}

TEST(BenchRunner, ATerminatedBenchRecordsNoneOfTheCellsInFlight) {
  // SIGTERM to the bench and its cells at once, as a scheduler cancelling the job sends it.
  const fs::path dir = FreshDir("term");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    // Opening a door: cells far longer than the test.
    execl(REPLAN_BINARY, REPLAN_BINARY, "bench", "--tasks", "t1", "--methods", "replan", "--seeds",
          "2", "--jobs", "2", "--out", dir.c_str(), "--quiet", nullptr);
    _exit(127);
  }
  setpgid(pid, pid);
  const auto start = std::chrono::steady_clock::now();
  auto logs = [&] {
    int n = 0;
    if (fs::is_directory(dir / "runs")) {
      for (const auto& e : fs::directory_iterator(dir / "runs")) n += e.path().extension() == ".log";
    }
    return n;
  };
  while (logs() < 2 && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));
  kill(-pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << "status " << status;
  EXPECT_TRUE(ReadBenchRecords(dir).empty());
}

TEST(BenchReport, WilsonIntervalsBracketTheRate) {
  auto [lo, hi] = WilsonInterval(9, 10);
  EXPECT_NEAR(lo, 0.596, 0.01);
  EXPECT_NEAR(hi, 0.982, 0.01);
  std::tie(lo, hi) = WilsonInterval(0, 10);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.278, 0.01);
}

}  // namespace
}  // namespace replan
