// MotionResult as JSON (for --json output and traces).
#pragma once

#include <nlohmann/json.hpp>

#include "replan/control/motion_controller.h"

namespace replan {

nlohmann::json ToJson(const MotionResult& result);
// A human-readable multi-line summary of a result.
std::string Summary(const MotionResult& result);

}  // namespace replan
