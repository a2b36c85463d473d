// The Slurm array script of the benchmark: its array and resources, the command each array task
// runs (executed by bash with a stand-in executable that prints its arguments), and config.json
// shared by the shards.
#include "replan/harness/bench_slurm.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "replan/common/error.h"

namespace replan {
namespace {

namespace fs = std::filesystem;

// A folder whose name a shell would split, expand and unquote, and Slurm would pattern-expand.
fs::path AwkwardDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("replan slurm " + name + " it's $HOME 100%");
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

BenchSettings Array(const fs::path& out, int shards) {
  BenchSettings s;
  s.tasks = {"t5"};
  s.methods = {"l2r", "replan"};
  s.run_args = {"--max-model-calls", "1"};
  s.seeds = 2;
  s.jobs = 2;
  s.shards = shards;
  s.out = out;
  s.binary = "/usr/bin/true";
  return s;
}

// Runs `script` with bash as array task `index` would; returns what it printed.
std::string RunAsArrayTask(const fs::path& script, int index) {
  const std::string cmd = "env -u REPLAN_TASKS SLURM_ARRAY_TASK_ID=" + std::to_string(index) +
                          " bash " + ShellQuote(script.string());
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[512];
    while (fgets(buf, sizeof(buf), p)) out += buf;
    pclose(p);
  }
  return out;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ShellQuote, LeavesPlainWordsAndQuotesTheRest) {
  EXPECT_EQ(ShellQuote("--max-model-calls"), "--max-model-calls");
  EXPECT_EQ(ShellQuote("/a/b.json,c:d=e@f+g%"), "/a/b.json,c:d=e@f+g%");
  EXPECT_EQ(ShellQuote(""), "''");
  EXPECT_EQ(ShellQuote("a b"), "'a b'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuote("$HOME"), "'$HOME'");
}

TEST(SlurmScript, AnArrayTaskPerShardWithCpusForEveryCellAtOnce) {
  BenchSettings s = Array("/results/x", 3);
  s.threads = 2;
  const std::string script = SlurmScript(s, "/work dir");
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(script.find("\n#SBATCH --array=0-2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("\n#SBATCH --cpus-per-task=4\n"), std::string::npos) << script;
  EXPECT_NE(script.find("\n#SBATCH --chdir=\"/work dir\"\n"), std::string::npos) << script;
  EXPECT_NE(script.find("\n#SBATCH --output=\"/results/x/slurm-%A_%a.out\"\n"), std::string::npos)
      << script;
  EXPECT_NE(script.find("--shard \"${SLURM_ARRAY_TASK_ID}/3\""), std::string::npos) << script;
}

TEST(SlurmScript, EveryArrayTaskRunsTheSameBenchOnItsShard) {
  const fs::path dir = AwkwardDir("run");
  const fs::path out = dir / "results";
  // A stand-in for the executable, in the awkward folder too: prints its environment's task
  // path and its arguments, one a line.
  const fs::path binary = dir / "fake replan";
  std::ofstream(binary) << "#!/bin/sh\nprintf 'REPLAN_TASKS=%s\\n' \"$REPLAN_TASKS\"\n"
                           "printf '%s\\n' \"$@\"\n";
  fs::permissions(binary, fs::perms::owner_all);
  BenchSettings s = Array(out, 2);
  s.binary = binary.string();
  s.llm = "openai:model?key_env=MY KEY";
  setenv("REPLAN_TASKS", "/my tasks/it's", 1);
  const std::string script_text = SlurmScript(s, dir);
  unsetenv("REPLAN_TASKS");
  const fs::path script = dir / "bench.sbatch";
  std::ofstream(script) << script_text;
  // Slurm's own patterns stay; the folder's '%' is doubled to stay a literal one.
  EXPECT_NE(script_text.find("#SBATCH --output=\"" + dir.string() + "%/results/slurm-%A_%a.out\""),
            std::string::npos)
      << script_text;
  for (int index : {0, 1}) {
    const std::vector<std::string> expected = {
        "REPLAN_TASKS=/my tasks/it's",
        "bench", "--tasks", "t5", "--methods", "l2r,replan", "--seeds", "2", "--first-seed", "0",
        "--llm", "openai:model?key_env=MY KEY", "--jobs", "2", "--threads", "1",
        "--cell-timeout", "3600", "--run-args", "--max-model-calls 1",
        "--shard", std::to_string(index) + "/2", "--out", out.string(), "--quiet"};
    EXPECT_EQ(Lines(RunAsArrayTask(script, index)), expected) << script_text;
  }
}

TEST(SlurmScript, APathALineCannotHoldIsRefused) {
  EXPECT_THROW(SlurmScript(Array("/results/a\nb", 2), "/w"), InputError);
  EXPECT_THROW(SlurmScript(Array("/results/a\\b", 2), "/w"), InputError);
}

TEST(BenchConfig, ShardsAcceptTheConfigurationTheScriptWrote) {
  const fs::path out = AwkwardDir("config") / "results";
  BenchSettings s = Array(out, 2);
  const fs::path script = WriteSlurmScript(s);
  EXPECT_EQ(script, fs::absolute(out / "bench.sbatch"));
  EXPECT_TRUE(fs::exists(out / "config.json"));
  for (s.shard = 0; s.shard < 2; ++s.shard) {
    s.jobs = 1 + s.shard;  // not part of the configuration
    EXPECT_NO_THROW(WriteBenchConfig(s));
  }
  s.seeds = 3;
  EXPECT_THROW(WriteBenchConfig(s), InputError);
  // Nothing but the two files: no temporary file is left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(out)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(BenchConfig, ShardsStartingTogetherAllAcceptOneWholeFile) {
  const fs::path out = AwkwardDir("race") / "results";
  const BenchSettings s = Array(out, 8);
  const auto start = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
  std::vector<pid_t> children;
  for (int shard = 0; shard < 8; ++shard) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      BenchSettings mine = s;
      mine.shard = shard;
      std::this_thread::sleep_until(start);
      try {
        WriteBenchConfig(mine);
        _exit(0);
      } catch (...) {
        _exit(1);
      }
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a shard refused the config";
  }
  std::ifstream in(out / "config.json");
  EXPECT_EQ(nlohmann::json::parse(in), BenchConfig(s));
}

}  // namespace
}  // namespace replan
