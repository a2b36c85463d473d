// Frame facts: the top-down hand frame nearest to a hand held some other way.
#include "replan/sim/frames.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace replan {
namespace {

// Row-major rotation matrix of the frame whose axes (columns) are x, y, z.
void FromAxes(const double x[3], const double y[3], const double z[3], mjtNum mat[9]) {
  for (int r = 0; r < 3; ++r) {
    mat[3 * r] = x[r];
    mat[3 * r + 1] = y[r];
    mat[3 * r + 2] = z[r];
  }
}

// The angle of the rotation between a frame and the top-down frame at `yaw`.
double AngleToTopDown(const mjtNum* mat, double yaw) {
  const double xd[3] = {std::cos(yaw), std::sin(yaw), 0}, yd[3] = {std::sin(yaw), -std::cos(yaw), 0};
  const double zd[3] = {0, 0, -1};
  double trace = 0;
  for (int r = 0; r < 3; ++r) trace += mat[3 * r] * xd[r] + mat[3 * r + 1] * yd[r] + mat[3 * r + 2] * zd[r];
  return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0));
}

TEST(Frames, AHandAlreadyPointingDownKeepsItsYaw) {
  for (double yaw : {-2.5, -0.3, 0.0, 1.2, 3.0}) {
    const double x[3] = {std::cos(yaw), std::sin(yaw), 0}, y[3] = {std::sin(yaw), -std::cos(yaw), 0};
    const double z[3] = {0, 0, -1};
    mjtNum mat[9];
    FromAxes(x, y, z, mat);
    EXPECT_NEAR(std::remainder(NearestTopDownYaw(mat) - yaw, 2 * M_PI), 0, 1e-12) << yaw;
  }
}

TEST(Frames, AHandPointingLevelTurnsDownAboutItsFingersClosingAxis) {
  // Into a vertical bar handle: approach axis level along +y, the fingers closing along -x,
  // the palm's x up. Pointing down with the least turn keeps the closing axis where it is.
  const double x[3] = {0, 0, 1}, y[3] = {-1, 0, 0}, z[3] = {0, 1, 0};
  mjtNum mat[9];
  FromAxes(x, y, z, mat);
  const double yaw = NearestTopDownYaw(mat);
  // The top-down frame's y at that yaw is the hand's y (up to the gripper's half turn).
  EXPECT_NEAR(std::abs(std::sin(yaw) * y[0] - std::cos(yaw) * y[1]), 1, 1e-9);
  // A quarter turn, the least any top-down frame is from a level approach axis, and no other
  // yaw is nearer.
  EXPECT_NEAR(AngleToTopDown(mat, yaw), M_PI / 2, 1e-9);
  for (double other = -M_PI; other < M_PI; other += 0.05) {
    EXPECT_GE(AngleToTopDown(mat, other) + 1e-9, AngleToTopDown(mat, yaw)) << other;
  }
}

TEST(Frames, NoTopDownYawIsNearerThanTheOneChosenForATiltedHand) {
  // A hand tilted 0.6 rad from top-down about a horizontal axis and turned 0.8 rad about world z.
  const double a = 0.6, b = 0.8;
  mjtNum tilt[9] = {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)};
  mjtNum turn[9] = {std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b), 0, 0, 0, 1};
  mjtNum down[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};  // the top-down frame at yaw 0
  mjtNum tmp[9], mat[9];
  mju_mulMatMat(tmp, tilt, down, 3, 3, 3);
  mju_mulMatMat(mat, turn, tmp, 3, 3, 3);
  const double yaw = NearestTopDownYaw(mat);
  for (double other = -M_PI; other < M_PI; other += 0.01) {
    EXPECT_GE(AngleToTopDown(mat, other) + 1e-9, AngleToTopDown(mat, yaw)) << other;
  }
  EXPECT_NEAR(AngleToTopDown(mat, yaw), a, 1e-9);
}

}  // namespace
}  // namespace replan
