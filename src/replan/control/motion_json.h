// MotionResult as JSON (for --json output and traces).
#pragma once

#include <nlohmann/json.hpp>

#include "replan/control/motion_controller.h"

namespace replan {

nlohmann::json ToJson(const MotionResult& result);
// A human-readable multi-line summary of a result.
std::string Summary(const MotionResult& result);

// One line of `replan motion --trace`, for control step `step` of program `program`: the servo's
// target and the gripper command the hand mode fixes, the palm (position, yaw, opening), the arm's
// joints as fractions of their range, each movable object's position, yaw, tilt and whether the
// hand holds it, each articulation's value.
nlohmann::json MotionTraceLine(const World& w, size_t program, int step);

}  // namespace replan
