// A run's page: report.html in its run folder, made from trace.jsonl alone (so any finished or
// interrupted run can be re-reported): the goal and the outcome, the run's video, and every
// event in order — plans and the verifier's verdicts, each subtask's reward program and motion
// result, each replanning stage with the image the perceiver looked at, the variants' answers and
// the consensus. Self-contained: it links only files of the run folder.
#pragma once

#include <filesystem>
#include <string>

namespace replan {

// `text` with <, >, & and " as HTML entities.
std::string HtmlEscape(const std::string& text);

// The page's HTML for the run folder `run_dir`; throws InputError when it holds no trace.
std::string RunPageHtml(const std::filesystem::path& run_dir);
// Writes <run_dir>/report.html and returns its path.
std::filesystem::path WriteRunPage(const std::filesystem::path& run_dir);

}  // namespace replan
