// Motion settings by name: "key=value" assignments for the command line and benchmark programs,
// each key with its range, and a one-line description of settings to print beside a result.
#pragma once

#include <string>
#include <vector>

#include "replan/control/motion_controller.h"

namespace replan {

struct MotionSettingKey {
  std::string name;
  std::string help;  // what it does, its unit and range
  bool stop_rule = false;  // sets a field of MotionSettings::stop (when an attempt stops)
};

// Every key ApplyMotionSetting accepts, in a stable order.
const std::vector<MotionSettingKey>& MotionSettingKeys();

// Sets one setting from "key=value". Throws InputError naming the key and the valid keys (an
// unknown key), or the range (a value that is not a number in it).
void ApplyMotionSetting(MotionSettings& settings, const std::string& assignment);

// "key=value" for every key, space-separated: what a measurement ran with.
std::string DescribeMotionSettings(const MotionSettings& settings);

// Only the keys whose value differs from `base`, e.g. "rollouts=20 horizon_s=0.4"; "defaults"
// when none does.
std::string DescribeMotionSettingChanges(const MotionSettings& settings,
                                         const MotionSettings& base = {});

}  // namespace replan
