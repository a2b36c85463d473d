// A motion's cost curve is thinned evenly for its trace, keeping where it began and ended.
#include <gtest/gtest.h>

#include "replan/control/motion_controller.h"
#include "replan/control/motion_json.h"

namespace replan {
namespace {

std::vector<CostSample> Ramp(int n) {
  std::vector<CostSample> curve;
  for (int i = 0; i < n; ++i) curve.push_back({0.015 * i, 1.0 - i / static_cast<double>(n), 2.0});
  return curve;
}

TEST(CostCurve, AShortCurveIsKeptWhole) { EXPECT_EQ(ThinCurve(Ramp(50), 200).size(), 50u); }

TEST(CostCurve, ALongCurveKeepsItsEndsAndEvenlySpacedPoints) {
  const auto curve = Ramp(5000);
  const auto thin = ThinCurve(curve, 200);
  ASSERT_EQ(thin.size(), 200u);
  EXPECT_DOUBLE_EQ(thin.front().t, curve.front().t);
  EXPECT_DOUBLE_EQ(thin.back().t, curve.back().t);
  const double step = thin[1].t - thin[0].t;
  for (size_t i = 1; i < thin.size(); ++i) EXPECT_NEAR(thin[i].t - thin[i - 1].t, step, 0.02);
}

TEST(CostCurve, TheResultsJsonCarriesItAsTriples) {
  MotionResult r;
  r.cost_curve = {{0, 1.23456, 2}, {0.015, 1.2, 1.9}};
  const auto j = ToJson(r);
  ASSERT_EQ(j["cost_curve"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["cost_curve"][0][1].get<double>(), 1.2346);
}

}  // namespace
}  // namespace replan
