// When an attempt stops for lack of progress (ProgressMonitor), as the motion controller and the
// stop-rule replay apply it.
#include "replan/control/stop_rule.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace replan {
namespace {

// The control step (1-based) at which `rule` stops an attempt whose costs are `primary(i)`,
// `total(i)`, or -1 within `steps`.
template <typename P, typename T>
int StopStep(const StopRule& rule, int steps, P primary, T total) {
  ProgressMonitor monitor(rule);
  for (int i = 0; i < steps; ++i) {
    if (monitor.Add(primary(i), total(i))) return i + 1;
  }
  return -1;
}

TEST(ProgressMonitor, AFlatPrimaryStopsOnceTheWindowAndTheLeastStepsHavePassed) {
  StopRule rule;
  rule.min_steps = 50;
  rule.window = 20;
  auto flat = [](int) { return 1.0; };
  EXPECT_EQ(StopStep(rule, 200, flat, flat), 50);
  rule.min_steps = 5;  // the window is the longer wait
  EXPECT_EQ(StopStep(rule, 200, flat, flat), 21);
}

TEST(ProgressMonitor, APrimaryThatKeepsFallingIsNeverStopped) {
  StopRule rule;
  rule.min_steps = 10;
  rule.window = 10;
  rule.min_improvement = 0.01;
  // 0.002 a step: 0.02 over every window.
  EXPECT_EQ(StopStep(rule, 400, [](int i) { return 1.0 - 0.002 * i; }, [](int) { return 1.0; }), -1);
  // Falling, then flat from step 100 on: stopped one window later.
  // 0.003 a step until step 100, then flat: the window's fall drops under 0.01 at step 107.
  auto falls_then_flat = [](int i) { return 1.0 - 0.003 * std::min(i, 100); };
  EXPECT_EQ(StopStep(rule, 400, falls_then_flat, [](int) { return 1.0; }), 108);
}

TEST(ProgressMonitor, ProgressOfTheTotalCountsOnlyWhenAskedFor) {
  StopRule rule;
  rule.min_steps = 10;
  rule.window = 10;
  auto flat = [](int) { return 1.0; };
  auto total_falls = [](int i) { return 5.0 - 0.01 * i; };  // 0.1 over every window
  EXPECT_EQ(StopStep(rule, 300, flat, total_falls), 11);
  rule.min_total_improvement = 0.05;
  EXPECT_EQ(StopStep(rule, 300, flat, total_falls), -1);
  rule.min_total_improvement = 0.5;  // more than it falls
  EXPECT_EQ(StopStep(rule, 300, flat, total_falls), 11);
}

TEST(ProgressMonitor, ARiseIsNotProgressAndTheBestSoFarIsWhatCounts) {
  StopRule rule;
  rule.min_steps = 1;
  rule.window = 10;
  // Swinging up and down around the same best: no progress.
  auto swings = [](int i) { return i % 2 ? 2.0 : 1.0; };
  EXPECT_EQ(StopStep(rule, 100, swings, swings), 11);
}

}  // namespace
}  // namespace replan
