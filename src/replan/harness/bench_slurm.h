// The benchmark grid as a Slurm job array: an sbatch script whose array task i runs
// `replan bench --shard i/n` with the same options, each shard writing its own records file
// into the one results folder, which `replan report` merges.
#pragma once

#include <filesystem>
#include <string>

#include "replan/harness/bench_runner.h"

namespace replan {

// The sbatch script of `settings` as an array of settings.shards tasks: task i runs
// settings.binary `bench` on shard i/shards with settings.jobs cells at once on jobs x threads
// CPUs, from `workdir`, its output in <out>/slurm-<job>_<i>.out; REPLAN_SCENES, REPLAN_TASKS,
// REPLAN_PROMPTS and REPLAN_KNOWLEDGE, when set in this process, are set there too. Throws
// InputError for a path a #SBATCH line cannot hold (a line break; a backslash in the out path).
std::string SlurmScript(const BenchSettings& settings, const std::filesystem::path& workdir);
// Writes config.json (WriteBenchConfig) and SlurmScript(settings, current directory) as
// <out>/bench.sbatch, whole or not at all; returns the script's absolute path.
std::filesystem::path WriteSlurmScript(const BenchSettings& settings);
// `word` as one word of a POSIX shell command: unchanged when it holds only characters no shell
// treats specially, else in single quotes (it's -> 'it'\''s').
std::string ShellQuote(const std::string& word);

}  // namespace replan
