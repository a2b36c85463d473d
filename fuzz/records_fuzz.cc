// Fuzzes the readers of benchmark records: the text as a results folder's records.jsonl, read and
// turned into the report's tables, and as a motion-suite JSONL file, read and tabulated.
#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "fuzz_common.h"
#include "replan/bench/motion_suite.h"
#include "replan/harness/bench_report.h"
#include "replan/harness/bench_runner.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace replan;
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    fs::path d = fuzz::ScratchDir() / "results";
    fs::create_directories(d);
    return d;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  const fs::path file = dir / "records.jsonl";
  fuzz::WriteFile(file, text);
  fuzz::ExpectOnlyInputErrors("bench records", [&] {
    const auto records = ReadBenchRecords(dir);
    (void)LatestRecords(records);
    const BenchTable table = Tabulate(records);
    (void)TableMarkdown(table);
    (void)TableCsv(table);
    (void)FailureCausesMarkdown(records);
    (void)CellStatsMarkdown(CellStatistics(records));
  });
  fuzz::ExpectOnlyInputErrors("suite records", [&] {
    const auto records = ReadSuiteRecords(file);
    std::set<std::string> tasks;
    for (const auto& r : records) tasks.insert(r.task);
    for (const auto& task : tasks) (void)LatestSuiteRecords(records, task, 10);
    (void)FormatSuiteTable(records);
  });
  return 0;
}
