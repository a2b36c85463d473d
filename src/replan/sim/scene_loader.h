// Reads a catalogue file and its MJCF into a Scene, validating every entry.
#pragma once

#include <filesystem>
#include <memory>

#include "replan/sim/scene.h"

namespace replan {

// Parses `catalogue`, loads the MJCF it names and resolves every name; throws InputError with
// file:line, the object and what was expected.
std::unique_ptr<Scene> LoadSceneCatalogue(const std::filesystem::path& catalogue);

}  // namespace replan
