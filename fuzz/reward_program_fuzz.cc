// Fuzzes the reward-program parser and validator: the text as a model would write it, checked
// against the names of every scene; a program that validates is compiled into a Cost, which must
// never meet a name or an argument the validator let through but the cost cannot use.
#include <string>

#include "fuzz_common.h"
#include "replan/control/cost.h"
#include "replan/control/reward_program.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace replan;
  static const auto& scenes = fuzz::Scenes();
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto& entry : scenes) {
    const Scene* scene = entry.second.get();
    const ProgramNames names = NamesOf(*scene);
    fuzz::ExpectOnlyInputErrors("reward program", [&] {
      ParseResult result = ParseRewardProgram(text, names);
      if (!result.ok()) {
        if (result.errors().empty()) fuzz::ReportUnexpected("reward program", "result", "no errors");
        (void)FormatProgramErrors(result.errors());
        return;
      }
      const fuzz::DataPtr d = fuzz::ReferenceData(scene->model());
      (void)Cost::Compile(result.program(), *scene, d.get());
    });
  }
  return 0;
}
