// Fuzzes the predicate language of task files: parsing and name resolution against every scene,
// then evaluation at the scene's reference pose (predicates that need a rendered image are
// parsed only).
#include <string>

#include "fuzz_common.h"
#include "replan/bench/predicate.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace replan;
  static const auto& scenes = fuzz::Scenes();
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto& entry : scenes) {
    const Scene* scene = entry.second.get();
    fuzz::ExpectOnlyInputErrors("predicate", [&] {
      const Predicate p = Predicate::Parse(text, *scene);
      if (p.needs_renderer()) return;
      const fuzz::DataPtr d = fuzz::ReferenceData(scene->model());
      PredicateContext ctx;
      ctx.m = scene->model();
      ctx.d = d.get();
      (void)p.Evaluate(ctx);
    });
  }
  return 0;
}
