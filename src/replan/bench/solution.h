// Reference solutions of benchmark tasks: test data for `replan motion-suite`, stored beside each
// task as `<id>.solution.yaml` and never shown to an agent (see docs/tasks.md).
//
// A solution is a list of steps, each a name and a reward program. Programs may hold
// placeholders resolved from a task instance's seed: `{<object>.colour}` is the object's colour
// this seed, and `{other:<object>.colour}` is the other one of the two colours the task's
// randomisation lets that object take.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "replan/bench/task.h"
#include "replan/sim/scene.h"

namespace replan {

struct SolutionStep {
  std::string name;     // e.g. "remove the red block"
  std::string program;  // reward program text, placeholders unresolved
  int line = 0;         // 1-based line of the program's first line in the file
};

struct Solution {
  std::string file;  // as shown in messages
  std::vector<SolutionStep> steps;
};

// `<dir>/<id>.solution.yaml` for the task file `<dir>/<id>.yaml`.
std::filesystem::path SolutionFileFor(const std::filesystem::path& task_file);
// True for `*.solution.yaml` (and .yml, .json): not a task file.
bool IsSolutionFile(const std::filesystem::path& path);

// Reads a solution file; throws InputError "<file>:<line>: <what>" on a malformed file.
Solution LoadSolution(const std::filesystem::path& file);
// The solution of a task (by bare id or path, as LoadTask takes).
Solution LoadSolutionOf(const std::string& task_id_or_path);

// Replaces every `{...}` placeholder in `program` using `objects` (a seed's objects with their
// colours, TaskInstance::Objects()) and the task's colour choices. An unknown placeholder throws
// InputError "<file>:<line>: unknown placeholder '{...}'; valid placeholders: ...", with the
// file line of the placeholder.
std::string ResolvePlaceholders(const SolutionStep& step, const std::string& file,
                                const std::vector<SceneObject>& objects, const Task& task);

}  // namespace replan
