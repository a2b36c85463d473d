// Motion settings by name: what the command line and the benchmark programs accept.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "replan/common/error.h"
#include "replan/control/motion_settings_text.h"

namespace replan {
namespace {

std::string ErrorOf(const std::string& assignment) {
  MotionSettings s;
  try {
    ApplyMotionSetting(s, assignment);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionSettingsText, SetsTheFieldsTheKeysName) {
  MotionSettings s;
  ApplyMotionSetting(s, "rollouts=20");
  ApplyMotionSetting(s, "horizon_s=0.35");
  ApplyMotionSetting(s, "solver_iterations=8");
  ApplyMotionSetting(s, "retract=0");
  ApplyMotionSetting(s, "min_steps=200");
  EXPECT_EQ(s.sampling.num_rollouts, 20);
  EXPECT_DOUBLE_EQ(s.sampling.horizon_s, 0.35);
  EXPECT_EQ(s.sampling.rollout_solver_iterations, 8);
  EXPECT_FALSE(s.retract.enabled);
  EXPECT_EQ(s.stop.min_steps, 200);
  EXPECT_EQ(DescribeMotionSettingChanges(s),
            "rollouts=20 horizon_s=0.35 solver_iterations=8 min_steps=200 retract=0");
  EXPECT_EQ(DescribeMotionSettingChanges(MotionSettings{}), "defaults");
  // Every key appears in the full description, so two measurements can be told apart.
  const std::string all = DescribeMotionSettings(s);
  for (const auto& key : MotionSettingKeys()) {
    EXPECT_NE(all.find(key.name + "="), std::string::npos) << key.name;
  }
}

TEST(MotionSettingsText, TheStopRulesKeysAreMarkedAndSetOnlyTheStopRule) {
  std::vector<std::string> stop_keys;
  for (const auto& key : MotionSettingKeys()) {
    MotionSettings s;
    const StopRule before = s.stop;
    for (const char* value : {"=1", "=0.01"}) {  // the first in the key's range
      try {
        ApplyMotionSetting(s, key.name + value);
        break;
      } catch (const InputError&) {
      }
    }
    const bool changed = s.stop.min_steps != before.min_steps || s.stop.window != before.window ||
                         s.stop.min_improvement != before.min_improvement ||
                         s.stop.min_total_improvement != before.min_total_improvement;
    EXPECT_EQ(changed, key.stop_rule) << key.name;
    if (key.stop_rule) stop_keys.push_back(key.name);
  }
  EXPECT_EQ(stop_keys, (std::vector<std::string>{"min_steps", "improvement_window",
                                                 "min_improvement", "min_total_improvement"}));
}

TEST(MotionSettingsText, SetsTheCarrysShapingSettings) {
  MotionSettings s;
  ApplyMotionSetting(s, "carry_descend_slope=0.5");
  ApplyMotionSetting(s, "carry_clearance_m=0.1");
  ApplyMotionSetting(s, "carry_shaping=0");
  EXPECT_DOUBLE_EQ(s.shaping.descend_slope, 0.5);
  EXPECT_DOUBLE_EQ(s.shaping.clearance_m, 0.1);
  EXPECT_FALSE(s.carry_shaping);
  EXPECT_EQ(DescribeMotionSettingChanges(s),
            "carry_shaping=0 carry_clearance_m=0.1 carry_descend_slope=0.5");
  EXPECT_NE(ErrorOf("carry_descend_within_fraction=2").find("[0, 1]"), std::string::npos);
}

TEST(MotionSettingsText, BadAssignmentsNameTheKeyAndWhatIsValid) {
  const std::string unknown = ErrorOf("rollout=20");
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("rollouts"), std::string::npos) << unknown;  // the valid keys listed
  EXPECT_NE(ErrorOf("rollouts").find("key=value"), std::string::npos);
  const std::string range = ErrorOf("rollouts=0");
  EXPECT_NE(range.find("[1, 1000]"), std::string::npos) << range;
  EXPECT_NE(ErrorOf("rollouts=2.5").find("whole number"), std::string::npos);
  EXPECT_NE(ErrorOf("horizon_s=abc").find("not a number"), std::string::npos);
  EXPECT_NE(ErrorOf("horizon_s=nan").find("not a number"), std::string::npos);
  EXPECT_NE(ErrorOf("horizon_s=1e308").find("[0.05, 5]"), std::string::npos);
  EXPECT_EQ(ErrorOf("horizon_s=0.5"), "");
}

}  // namespace
}  // namespace replan
