#include "replan/control/spline.h"

#include <gtest/gtest.h>

#include "replan/common/error.h"

namespace replan {
namespace {

// Three knots over 1 s holding x = 0, 1, 0 (other dimensions zero).
SplinePolicy Tent(SplineKind kind) {
  SplinePolicy p(kind, 3, 1.0);
  p.Hold({0, 0, 0, 0, 0}, 10.0);
  p.knot(1)[0] = 1.0;
  return p;
}

TEST(Spline, ZeroOrderHoldsEachKnotUntilTheNext) {
  SplinePolicy p = Tent(SplineKind::kZero);
  EXPECT_DOUBLE_EQ(p.Evaluate(10.2)[0], 0.0);
  EXPECT_DOUBLE_EQ(p.Evaluate(10.6)[0], 1.0);
}

TEST(Spline, LinearInterpolatesBetweenKnots) {
  SplinePolicy p = Tent(SplineKind::kLinear);
  EXPECT_NEAR(p.Evaluate(10.25)[0], 0.5, 1e-12);
  EXPECT_NEAR(p.Evaluate(10.75)[0], 0.5, 1e-12);
  EXPECT_NEAR(p.Evaluate(10.5)[0], 1.0, 1e-9);
}

TEST(Spline, CubicPassesThroughKnotsAndIsSmooth) {
  SplinePolicy p = Tent(SplineKind::kCubic);
  EXPECT_NEAR(p.Evaluate(10.0)[0], 0.0, 1e-12);
  EXPECT_NEAR(p.Evaluate(10.5)[0], 1.0, 1e-9);
  // Symmetric tent: the cubic peaks at the middle knot and is symmetric around it.
  EXPECT_NEAR(p.Evaluate(10.4)[0], p.Evaluate(10.6)[0], 1e-9);
  EXPECT_GT(p.Evaluate(10.25)[0], 0.5);  // a cubic through the peak bulges above the chord
}

TEST(Spline, ClampsOutsideTheHorizon) {
  SplinePolicy p = Tent(SplineKind::kLinear);
  EXPECT_DOUBLE_EQ(p.Evaluate(5.0)[0], 0.0);
  EXPECT_NEAR(p.Evaluate(20.0)[0], 0.0, 1e-9);
}

TEST(Spline, ResampleShiftsThePolicyInTime) {
  SplinePolicy p = Tent(SplineKind::kLinear);
  SplinePolicy q(SplineKind::kLinear, 3, 1.0);
  q.ResampleFrom(p, 10.25);
  EXPECT_NEAR(q.knot(0)[0], 0.5, 1e-12);   // p at 10.25
  EXPECT_NEAR(q.knot(1)[0], 0.5, 1e-12);   // p at 10.75
  EXPECT_NEAR(q.knot(2)[0], 0.0, 1e-9);    // p past its end holds the last knot
}

TEST(Spline, ParsesKindNamesAndRejectsOthers) {
  EXPECT_EQ(ParseSplineKind("cubic"), SplineKind::kCubic);
  try {
    ParseSplineKind("quintic");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero, linear, cubic"), std::string::npos);
  }
}

}  // namespace
}  // namespace replan
