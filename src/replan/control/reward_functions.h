// The one table of functions a reward program may call: their names, arguments, types and
// ranges. reward_program.cc checks calls against it and docs/reward-api.md documents it; to add a
// function, add a row in reward_functions.cc and a section in the document.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "replan/control/reward_program.h"

namespace replan {

// One argument of a program function.
struct RewardParam {
  // What the argument must be.
  enum class Type { kPoint, kObject, kArticulation, kNumber, kIndex, kBool };
  // Where the checked value goes in the program.
  enum class Slot { kA, kB, kValue, kPrimary, kIndex, kDuration };

  // An interval of allowed numbers.
  struct Range {
    double lo = 0;
    double hi = 0;
    bool lo_open = false;  // true: lo itself is not allowed
    bool hi_open = false;  // true: hi itself is not allowed

    // True when x lies in the interval.
    bool Contains(double x) const;
    // "(0, 2] m"; `unit` may be empty.
    std::string ToString(std::string_view unit) const;
  };

  std::string_view name;
  Type type;
  Slot slot;
  bool required;
  std::optional<Range> range = std::nullopt;  // for numbers
  std::string_view unit = "";                 // "m", "s" or empty
  std::string_view default_text = "";         // shown in the signature of optional arguments
};

// One function a program may call.
struct RewardFunction {
  // What a call does to the program.
  enum class Role { kReset, kTerm, kSetPrimary, kExecute };

  std::string_view name;
  Role role;
  TermKind kind;  // the term a kTerm call makes; unused for other roles
  std::vector<RewardParam> params;
};

// Every program function, in the order the API document lists them.
const std::vector<RewardFunction>& RewardFunctions();

// The function called `name`, or nullptr.
const RewardFunction* FindRewardFunction(std::string_view name);

// How to call it, e.g. "minimize_l2_distance_reward(a, b, primary_reward=False)".
std::string Signature(const RewardFunction& f);

// A number as messages show it: 0.5, 120, 1e-05.
std::string FormatNumber(double x);

}  // namespace replan
