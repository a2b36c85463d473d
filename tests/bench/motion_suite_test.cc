// The motion suite's bookkeeping: medians, the Markdown table, JSONL records and resuming.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "replan/bench/motion_suite.h"
#include "replan/common/error.h"

namespace replan {
namespace {
namespace fs = std::filesystem;

SuiteStepRecord Step(const std::string& name, bool success, int steps, double wall_s) {
  SuiteStepRecord s;
  s.name = name;
  s.run = true;
  s.success = success;
  s.reason = success ? "converged" : "timeout";
  s.control_steps = steps;
  s.wall_time_s = wall_s;
  return s;
}

SuiteRecord Record(const std::string& task, uint64_t seed, std::vector<SuiteStepRecord> steps,
                   bool task_success) {
  SuiteRecord r;
  r.task = task;
  r.seed = seed;
  r.steps = std::move(steps);
  r.task_success = task_success;
  for (const auto& s : r.steps) r.wall_time_s += s.wall_time_s;
  return r;
}

std::vector<SuiteRecord> Synthetic() {
  SuiteStepRecord skipped;
  skipped.name = "open";
  return {
      Record("t3", 0, {Step("remove", true, 100, 10), Step("open", true, 300, 30)}, true),
      Record("t3", 1, {Step("remove", true, 200, 20), Step("open", false, 1500, 90)}, false),
      Record("t3", 2, {Step("remove", false, 3000, 60), skipped}, false),
      Record("t1", 0, {Step("open", true, 250, 25)}, true),
  };
}

TEST(MotionSuite, MedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(Median({}), 0);
}

TEST(MotionSuite, ChainSucceedsOnlyWhenEveryStepAndThePredicateDo) {
  const auto records = Synthetic();
  EXPECT_TRUE(records[0].chain_success());
  EXPECT_FALSE(records[1].chain_success());
  SuiteRecord steps_ok_task_not = records[0];
  steps_ok_task_not.task_success = false;
  EXPECT_FALSE(steps_ok_task_not.chain_success());
}

TEST(MotionSuite, TableCountsRatesOverRunsAndMediansPerPrimitive) {
  const std::string table = FormatSuiteTable(Synthetic());
  // remove: 2 of 3 seeds, median of 100/200/3000 steps and 10/20/60 s.
  EXPECT_NE(table.find("| t3 | remove | 2/3 (67 %) | 200 | 20.0 |"), std::string::npos) << table;
  // open ran in two seeds only (the third stopped at remove): median of 300 and 1500.
  EXPECT_NE(table.find("| t3 | open | 1/2 (50 %) | 900 | 60.0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| t1 | open | 1/1 (100 %) | 250 | 25.0 |"), std::string::npos) << table;
  // Rows keep file order: t3's steps before t1's.
  EXPECT_LT(table.find("| t3 | open"), table.find("| t1 | open"));
  EXPECT_NE(table.find("| t3 | 1/3 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| t1 | 1/1 |"), std::string::npos) << table;
  EXPECT_NE(table.find("Total wall time: 235 s"), std::string::npos) << table;
}

TEST(MotionSuite, RealTimeFactorIsSimulatedOverWallTimeOfTheRunsThatRecordedIt) {
  auto records = Synthetic();
  records[0].steps[0].sim_time_s = 5;   // remove: 5 s simulated in 10 s of wall time
  records[1].steps[0].sim_time_s = 15;  // ... and 15 s in 20 s
  const std::string table = FormatSuiteTable(records);
  // (5 + 15) / (10 + 20); seed 2's run has no simulated time (an older record) and is left out.
  EXPECT_NE(table.find("| t3 | remove | 2/3 (67 %) | 200 | 20.0 | 0.67 |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| t1 | open | 1/1 (100 %) | 250 | 25.0 | – |"), std::string::npos) << table;
  // The simulated time survives a round trip through the records.
  EXPECT_DOUBLE_EQ(SuiteRecordFromJson(ToJson(records[0])).steps[0].sim_time_s, 5);
}

TEST(MotionSuite, ResumeSkipsRecordedSeedsAndSurvivesACutLine) {
  const fs::path file = fs::temp_directory_path() / "replan_suite_test.jsonl";
  fs::remove(file);
  EXPECT_TRUE(ReadSuiteRecords(file).empty());
  const auto records = Synthetic();
  AppendSuiteRecord(file, records[0]);
  AppendSuiteRecord(file, records[2]);
  std::ofstream(file, std::ios::app) << "{\"task\": \"t3\", \"seed\": 1, \"ste";  // interrupted
  const auto read = ReadSuiteRecords(file);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[1].seed, 2u);
  EXPECT_EQ(read[1].steps[0].control_steps, 3000);
  EXPECT_FALSE(read[1].steps[1].run);
  EXPECT_EQ(FormatSuiteTable(read), FormatSuiteTable({records[0], records[2]}));
  EXPECT_EQ(PendingSuiteSeeds(read, "t3", 4), (std::vector<uint64_t>{1, 3}));
  EXPECT_EQ(PendingSuiteSeeds(read, "t1", 2), (std::vector<uint64_t>{0, 1}));
  EXPECT_EQ(PendingSuiteSeeds(read, "t3", 4, 2), (std::vector<uint64_t>{3}));  // --first-seed 2
  fs::remove(file);
}

TEST(MotionSuite, ARecordWithAFieldMissingOrOfAnotherTypeIsRefusedByName) {
  const nlohmann::json good = ToJson(Synthetic()[0]);
  ASSERT_TRUE(ParseSuiteRecord(good));
  auto refused = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    std::string error;
    EXPECT_FALSE(ParseSuiteRecord(j, &error)) << j.dump();
    return error;
  };
  EXPECT_EQ(refused([](auto& j) { j.erase("seed"); }), "missing field 'seed'");
  EXPECT_EQ(refused([](auto& j) { j["seed"] = "one"; }), "field 'seed' is not a whole number >= 0");
  EXPECT_EQ(refused([](auto& j) { j["steps"] = 3; }), "field 'steps' is not a list");
  EXPECT_EQ(refused([](auto& j) { j["steps"][0]["control_steps"] = -2; }),
            "field 'control_steps' is not a whole number >= 0");
  EXPECT_EQ(refused([](auto& j) { j["steps"][0]["control_steps"] = 1e12; }),
            "field 'control_steps' is not a whole number >= 0");
  EXPECT_EQ(refused([](auto& j) { j["steps"][0]["control_steps"] = 5000000000ull; }),
            "field 'control_steps' is out of range");
  EXPECT_EQ(refused([](auto& j) { j["wall_time_s"] = nullptr; }),
            "field 'wall_time_s' is not a number");
  EXPECT_EQ(refused([](auto& j) { j["steps"][0]["sim_time_s"] = true; }),
            "field 'sim_time_s' is not a number");
  // Per-step costs, when a record has them, are lists of numbers.
  nlohmann::json costs = good;
  costs["steps"][0]["attempt_steps"] = {3};
  costs["steps"][0]["primary_costs"] = {0.5, 0.25, 0.01};
  costs["steps"][0]["total_costs"] = {0.75, 0.5, 0.02};
  ASSERT_TRUE(ParseSuiteRecord(costs));
  EXPECT_EQ(ParseSuiteRecord(costs)->steps[0].primary_costs, (std::vector<double>{0.5, 0.25, 0.01}));
  EXPECT_EQ(ToJson(*ParseSuiteRecord(costs)), costs);
  EXPECT_EQ(refused([&](auto& j) { j = costs; j["steps"][0]["primary_costs"][1] = "x"; }),
            "field 'primary_costs' is not a list of numbers");
  EXPECT_EQ(refused([&](auto& j) { j = costs; j["steps"][0]["attempt_steps"] = {-1}; }),
            "field 'attempt_steps' is not a list of whole numbers >= 0");
  // So is the primary's cost after the retract; a record without it reads as not recorded.
  nlohmann::json after = good;
  after["steps"][0]["primary_after_retract"] = 0.35;
  ASSERT_TRUE(ParseSuiteRecord(after));
  EXPECT_EQ(ParseSuiteRecord(after)->steps[0].primary_after_retract, 0.35);
  EXPECT_EQ(ToJson(*ParseSuiteRecord(after)), after);
  EXPECT_EQ(ParseSuiteRecord(good)->steps[0].primary_after_retract, -1);
  EXPECT_EQ(refused([&](auto& j) { j = after; j["steps"][0]["primary_after_retract"] = "x"; }),
            "field 'primary_after_retract' is not a number");
  // An older record without the simulated time still reads, with 0.
  nlohmann::json old = good;
  old["steps"][0].erase("sim_time_s");
  ASSERT_TRUE(ParseSuiteRecord(old));
  EXPECT_EQ(ParseSuiteRecord(old)->steps[0].sim_time_s, 0);
  // The throwing form says which field.
  nlohmann::json bad = good;
  bad["task"] = 7;
  EXPECT_THROW(
      {
        try {
          SuiteRecordFromJson(bad);
        } catch (const InputError& e) {
          EXPECT_STREQ(e.what(), "suite record: field 'task' is not a string");
          throw;
        }
      },
      InputError);
}

TEST(MotionSuite, AReMeasuredSeedCountsOnceWithItsLatestRecord) {
  auto records = Synthetic();
  // Seed 2 of t3 measured again after a fix, appended to the older records.
  records.push_back(
      Record("t3", 2, {Step("remove", true, 150, 15), Step("open", true, 250, 25)}, true));
  const auto t3 = LatestSuiteRecords(records, "t3", 3);
  ASSERT_EQ(t3.size(), 3u);
  EXPECT_EQ(t3[2].seed, 2u);
  EXPECT_TRUE(t3[2].chain_success());
  EXPECT_EQ(t3[2].steps[0].control_steps, 150);
  const std::string table = FormatSuiteTable(t3);
  EXPECT_NE(table.find("| t3 | remove | 3/3 (100 %) |"), std::string::npos) << table;
  // Only the seeds asked for, in seed order.
  const auto later = LatestSuiteRecords(records, "t3", 3, 1);
  ASSERT_EQ(later.size(), 2u);
  EXPECT_EQ(later[0].seed, 1u);
  EXPECT_TRUE(LatestSuiteRecords(records, "t3", 3, 3).empty());
  EXPECT_TRUE(LatestSuiteRecords(records, "t9", 3).empty());
}

}  // namespace
}  // namespace replan
