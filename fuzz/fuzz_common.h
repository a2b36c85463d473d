// Helpers shared by the fuzz targets: a private scratch folder for inputs that the code under
// test reads from files, the repository's scenes loaded once, and the rule for exceptions.
//
// Rule: bad input must end in an InputError (what `replan` prints as "error: ..." with exit 2).
// Any other exception escaping the code under test is a finding, like a crash: the target
// prints it and aborts, so libFuzzer saves the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "replan/sim/scene.h"

namespace replan::fuzz {

// A folder for this process's files, created on first use and removed at exit.
const std::filesystem::path& ScratchDir();

// Writes `text` to `file`, replacing it.
void WriteFile(const std::filesystem::path& file, const std::string& text);

// Every scene package of the source tree (scenes/*/catalogue.yaml), by name, loaded once.
const std::map<std::string, std::shared_ptr<const Scene>>& Scenes();

// mjData of `m` at its reference pose (positions computed), freed when it goes out of scope, so
// a target that throws from the code under test leaks nothing.
using DataPtr = std::unique_ptr<mjData, decltype(&mj_deleteData)>;
DataPtr ReferenceData(const mjModel* m);

// The value of a top-level `key:` line of a YAML text ("" when there is none), e.g. the scene a
// task file names, so a target can pick the matching preloaded scene.
std::string TopLevelValue(const std::string& text, const std::string& key);

// Runs `body`; an InputError is the expected answer to bad input and is swallowed, any other
// exception is reported and aborts.
template <typename F>
void ExpectOnlyInputErrors(const char* what, F&& body);

[[noreturn]] void ReportUnexpected(const char* what, const char* kind, const char* message);

}  // namespace replan::fuzz

#include "replan/common/error.h"

template <typename F>
void replan::fuzz::ExpectOnlyInputErrors(const char* what, F&& body) {
  try {
    body();
  } catch (const replan::InputError&) {
    // A clear error for bad input: the intended outcome.
  } catch (const std::exception& e) {
    ReportUnexpected(what, typeid(e).name(), e.what());
  } catch (...) {
    ReportUnexpected(what, "unknown", "");
  }
}
