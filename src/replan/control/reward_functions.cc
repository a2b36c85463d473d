#include "replan/control/reward_functions.h"

#include <cstdio>

namespace replan {
namespace {

using Type = RewardParam::Type;
using Slot = RewardParam::Slot;
using Role = RewardFunction::Role;

constexpr RewardParam::Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr RewardParam::Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }

const RewardParam kPrimaryParam{"primary_reward", Type::kBool, Slot::kPrimary, false,
                                std::nullopt,     "",          "False"};

}  // namespace

const std::vector<RewardFunction>& RewardFunctions() {
  static const auto* const kFunctions = new std::vector<RewardFunction>{
      {"reset_reward", Role::kReset, TermKind::kMinimizeDistance, {}},
      {"minimize_l2_distance_reward",
       Role::kTerm,
       TermKind::kMinimizeDistance,
       {{"a", Type::kPoint, Slot::kA, true}, {"b", Type::kPoint, Slot::kB, true}, kPrimaryParam}},
      {"maximize_l2_distance_reward",
       Role::kTerm,
       TermKind::kMaximizeDistance,
       {{"a", Type::kPoint, Slot::kA, true},
        {"b", Type::kPoint, Slot::kB, true},
        {"distance", Type::kNumber, Slot::kValue, false, OpenClosed(0, 2), "m", "None"},
        kPrimaryParam}},
      {"set_joint_fraction_reward",
       Role::kTerm,
       TermKind::kJointFraction,
       {{"joint", Type::kArticulation, Slot::kA, true},
        {"fraction", Type::kNumber, Slot::kValue, true, Closed(0, 1)},
        kPrimaryParam}},
      {"lift",
       Role::kTerm,
       TermKind::kLift,
       {{"obj", Type::kObject, Slot::kA, true},
        {"height", Type::kNumber, Slot::kValue, true, OpenClosed(0, 0.5), "m"},
        kPrimaryParam}},
      {"stack_reward",
       Role::kTerm,
       TermKind::kStack,
       {{"a", Type::kObject, Slot::kA, true}, {"b", Type::kObject, Slot::kB, true}, kPrimaryParam}},
      {"set_gripper_reward",
       Role::kTerm,
       TermKind::kGripper,
       {{"fraction", Type::kNumber, Slot::kValue, true, Closed(0, 1)}, kPrimaryParam}},
      {"set_primary_reward",
       Role::kSetPrimary,
       TermKind::kMinimizeDistance,
       {{"index", Type::kIndex, Slot::kIndex, true}}},
      {"execute_plan",
       Role::kExecute,
       TermKind::kMinimizeDistance,
       {{"duration", Type::kNumber, Slot::kDuration, false, OpenClosed(0, 120), "s", "None"}}},
  };
  return *kFunctions;
}

const RewardFunction* FindRewardFunction(std::string_view name) {
  for (const auto& f : RewardFunctions()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string Signature(const RewardFunction& f) {
  std::string out = std::string(f.name) + "(";
  for (size_t i = 0; i < f.params.size(); ++i) {
    if (i) out += ", ";
    out += f.params[i].name;
    if (!f.params[i].required) {
      out += '=';
      out += f.params[i].default_text;
    }
  }
  return out + ")";
}

std::string FormatNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", x);
  return buffer;
}

bool RewardParam::Range::Contains(double x) const {
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string RewardParam::Range::ToString(std::string_view unit) const {
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on chains of operator+ here.
  std::string out(1, lo_open ? '(' : '[');
  out += FormatNumber(lo);
  out += ", ";
  out += FormatNumber(hi);
  out += hi_open ? ')' : ']';
  if (!unit.empty()) {
    out += ' ';
    out += unit;
  }
  return out;
}

std::string_view TermFunctionName(TermKind kind) {
  for (const auto& f : RewardFunctions()) {
    if (f.role == Role::kTerm && f.kind == kind) return f.name;
  }
  return "";
}

std::vector<std::string> RewardFunctionNames() {
  std::vector<std::string> out;
  for (const auto& f : RewardFunctions()) out.emplace_back(f.name);
  return out;
}

}  // namespace replan
