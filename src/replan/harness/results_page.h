// A results folder's pages: index.html with the success table (each cell linking to its runs'
// pages), the published figures beside ours, the failure causes and what each cell cost; and the
// plots it embeds (success per method with Wilson intervals; where each method's wall time goes),
// drawn by gnuplot as SVG and PNG into plots/.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "replan/harness/bench_report.h"

namespace replan {

// Where a record's run folder is: its run_dir when that exists, else a folder of the same name
// under <results>/runs (records merged from another machine keep that machine's paths).
std::filesystem::path RunFolderOf(const nlohmann::json& record, const std::filesystem::path& results);

// Records written by an older version lack some fields (the time split, tokens): they are filled
// in from the run's trace where the run folder is at hand.
void FillFromTraces(std::vector<nlohmann::json>& records, const std::filesystem::path& results);

// The gnuplot script that draws `kind` ("success" or "time") from `data` into `output` with
// `terminal` ("svg" or "pngcairo"). `series` names the data's series (methods, or time parts).
std::string GnuplotScript(const std::string& kind, const std::filesystem::path& data,
                          const std::filesystem::path& output, const std::string& terminal,
                          const std::vector<std::string>& series);

struct ResultsPageOutput {
  std::filesystem::path index;          // index.html
  std::vector<std::filesystem::path> plots;  // the SVG and PNG files drawn
  std::vector<std::string> warnings;    // e.g. gnuplot missing: the page then has no plots
};

// Writes <results>/plots/* and <results>/index.html for `records` (all shards merged); writes a
// run's report.html where its folder holds a trace but no page yet.
ResultsPageOutput WriteResultsPage(const std::filesystem::path& results,
                                   const std::vector<nlohmann::json>& records,
                                   const PublishedFigures& published);

}  // namespace replan
