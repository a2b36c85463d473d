// Fuzzes the task loader: YAML (or JSON) text as a task file, loaded with the preloaded scene it
// names (so no MJCF is compiled per input); a task that loads has its success predicate and its
// locks' conditions evaluated at the scene's reference pose.
#include <string>

#include "fuzz_common.h"
#include "replan/bench/task.h"

namespace {

void EvaluateAtReference(const replan::Task& task) {
  using namespace replan;
  const mjModel* m = task.scene->model();
  const fuzz::DataPtr d = fuzz::ReferenceData(m);
  PredicateContext ctx;
  ctx.m = m;
  ctx.d = d.get();
  if (!task.success.needs_renderer()) (void)task.success.Evaluate(ctx);
  for (const Lock& lock : task.locks) {
    if (!lock.unlocked_while.needs_renderer()) (void)lock.unlocked_while.Evaluate(ctx);
  }
  for (const Placement& p : task.placements) {
    if (p.when && !p.when->needs_renderer()) (void)p.when->Evaluate(ctx);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace replan;
  static const auto& scenes = fuzz::Scenes();
  static const auto file = fuzz::ScratchDir() / "task.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::WriteFile(file, text);
  // The scene the file names, else the first: a mismatch is then the loader's error to report.
  auto it = scenes.find(fuzz::TopLevelValue(text, "scene"));
  if (it == scenes.end()) it = scenes.begin();
  fuzz::ExpectOnlyInputErrors("task", [&] { EvaluateAtReference(LoadTask(file.string(), it->second)); });
  return 0;
}
