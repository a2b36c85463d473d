#include "replan/harness/bench_slurm.h"

#include <fmt/format.h>

#include <cstdlib>
#include <vector>

#include "replan/common/error.h"
#include "replan/common/files.h"

namespace replan {

namespace fs = std::filesystem;

namespace {

// The variables of the search paths a cell reads (scenes, tasks, prompts, knowledge).
constexpr const char* kForwardedEnv[] = {"REPLAN_SCENES", "REPLAN_TASKS", "REPLAN_PROMPTS",
                                         "REPLAN_KNOWLEDGE"};

// `value` as the argument of a #SBATCH option: sbatch reads quotes and backslash escapes there
// and takes an unquoted '#' as the start of a comment.
std::string SbatchQuote(const std::string& value) {
  std::string out = "\"";
  for (char c : value) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void CheckSbatchPath(const fs::path& path, const char* what) {
  if (path.string().find('\n') != std::string::npos) {
    throw InputError(fmt::format("{} '{}' holds a line break, which a #SBATCH line cannot", what,
                                 path.string()));
  }
}

}  // namespace

std::string ShellQuote(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-./,:=@+%") == std::string::npos;
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string SlurmScript(const BenchSettings& s, const fs::path& workdir) {
  const fs::path out = fs::absolute(s.out).lexically_normal();
  CheckSbatchPath(out, "the results folder");
  CheckSbatchPath(workdir, "the working directory");
  if (out.string().find('\\') != std::string::npos) {
    throw InputError("the results folder '" + out.string() +
                     "' holds a backslash, which turns off Slurm's output file names per task");
  }
  // Slurm's file name pattern, a '%' of the folder's own name doubled to stay a literal one.
  std::string output;
  for (char c : (out / "slurm-").string()) output += c == '%' ? std::string("%%") : std::string(1, c);
  output += "%A_%a.out";
  std::string script = fmt::format(
      "#!/bin/bash\n"
      "# replan bench as a Slurm job array: array task i runs shard i/{0} of the grid and writes\n"
      "# its cells to records-<i>of{0}.jsonl in the results folder; `replan report` merges them.\n"
      "# Submitting this script again resumes: recorded cells are skipped. Options given to\n"
      "# sbatch on its command line (--partition, --time, ...) add to or override these.\n"
      "#SBATCH --job-name=replan-bench\n"
      "#SBATCH --array=0-{1}\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task={2}\n"
      "#SBATCH --chdir={3}\n"
      "#SBATCH --output={4}\n"
      "set -eu\n"
      "# Rendering is headless (EGL on Mesa's surfaceless platform): no display and no GPU needed.\n",
      s.shards, s.shards - 1, s.jobs * s.threads, SbatchQuote(workdir.string()),
      SbatchQuote(output));
  for (const char* name : kForwardedEnv) {
    if (const char* value = std::getenv(name); value && *value) {
      script += fmt::format("export {}={}\n", name, ShellQuote(value));
    }
  }
  std::vector<std::string> lines = {
      ShellQuote(s.binary) + " bench",
      "--tasks " + ShellQuote(fmt::format("{}", fmt::join(s.tasks, ","))),
      "--methods " + ShellQuote(fmt::format("{}", fmt::join(s.methods, ","))),
      fmt::format("--seeds {} --first-seed {}", s.seeds, s.first_seed),
      "--llm " + ShellQuote(s.llm),
      fmt::format("--jobs {} --threads {} --cell-timeout {}", s.jobs, s.threads, s.cell_timeout_s)};
  if (!s.run_args.empty()) {
    lines.push_back("--run-args " + ShellQuote(fmt::format("{}", fmt::join(s.run_args, " "))));
  }
  lines.push_back(fmt::format("--shard \"${{SLURM_ARRAY_TASK_ID}}/{}\"", s.shards));
  lines.push_back("--out " + ShellQuote(out.string()) + " --quiet");
  script += fmt::format("exec {}\n", fmt::join(lines, " \\\n  "));
  return script;
}

fs::path WriteSlurmScript(const BenchSettings& s) {
  const std::string script = SlurmScript(s, fs::current_path());
  WriteBenchConfig(s);
  const fs::path file = s.out / "bench.sbatch";
  WriteFileWhole(file, script, 0755);  // never half a script
  return fs::absolute(file).lexically_normal();
}

}  // namespace replan
