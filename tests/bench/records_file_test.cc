// Records files (JSONL) after a writer was killed mid-line: the next record starts on a line of
// its own, the cut line is dropped, and its cell is pending again.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "replan/bench/motion_suite.h"

namespace replan {
namespace {
namespace fs = std::filesystem;

SuiteRecord Record(uint64_t seed) {
  SuiteRecord r;
  r.task = "t3";
  r.seed = seed;
  SuiteStepRecord open;
  open.name = "open";
  open.run = true;
  open.success = true;
  open.reason = "converged";
  open.control_steps = 100;
  open.wall_time_s = 1.5;
  r.steps.push_back(open);
  r.task_success = true;
  r.wall_time_s = 1.5;
  return r;
}

std::vector<std::string> Lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(RecordsFile, ResumeAfterACutLastLineDropsItAndRerunsItsCell) {
  const fs::path file =
      fs::temp_directory_path() / ("replan_cut_records_" + std::to_string(::getpid()) + ".jsonl");
  fs::remove(file);
  AppendSuiteRecord(file, Record(0));
  std::ofstream(file, std::ios::app) << "{\"task\": \"t3\", \"seed\": 1, \"ste";  // killed here
  // What --resume does: read, run the pending seeds, append their records.
  const auto before = ReadSuiteRecords(file);
  ASSERT_EQ(PendingSuiteSeeds(before, "t3", 3), (std::vector<uint64_t>{1, 2}));
  AppendSuiteRecord(file, Record(1));
  AppendSuiteRecord(file, Record(2));
  const auto lines = Lines(file);
  ASSERT_EQ(lines.size(), 3u);
  for (const std::string& line : lines) {
    EXPECT_FALSE(nlohmann::json::parse(line, nullptr, false).is_discarded()) << line;
  }
  const auto after = ReadSuiteRecords(file);
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(after[1].seed, 1u);
  EXPECT_TRUE(PendingSuiteSeeds(after, "t3", 3).empty());
  fs::remove(file);
}

TEST(RecordsFile, InvalidUtf8InARecordIsReplacedNotThrown) {
  const fs::path file =
      fs::temp_directory_path() / ("replan_utf8_records_" + std::to_string(::getpid()) + ".jsonl");
  fs::remove(file);
  SuiteRecord r = Record(0);
  r.steps[0].name = "op\xff\xfen";
  EXPECT_NO_THROW(AppendSuiteRecord(file, r));
  const auto read = ReadSuiteRecords(file);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].steps[0].name, "op\xEF\xBF\xBD\xEF\xBF\xBDn");  // U+FFFD for each bad byte
  fs::remove(file);
}

}  // namespace
}  // namespace replan
