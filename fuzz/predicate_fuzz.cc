// Fuzzes the predicate language of task files: parsing and name resolution against every scene,
// then evaluation at the scene's reference pose (predicates that need a rendered image are
// parsed only).
#include <mujoco/mujoco.h>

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
      mjData* d = mj_makeData(scene->model());
      mj_forward(scene->model(), d);
      PredicateContext ctx;
      ctx.m = scene->model();
      ctx.d = d;
      try {
        (void)p.Evaluate(ctx);
      } catch (...) {
        mj_deleteData(d);
        throw;
      }
      mj_deleteData(d);
    });
  }
  return 0;
}
