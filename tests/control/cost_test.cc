// Cost terms against values computed by hand from the cabinet scene's state.
#include "replan/control/cost.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "replan/sim/world.h"

#include "cabinet_fixture.h"

namespace replan {
namespace {

using CostOnCabinet = CabinetFixture;

TEST_F(CostOnCabinet, SmoothL2MatchesItsFormula) {
  double r[3] = {0.3, -0.4, 0};
  EXPECT_NEAR(SmoothL2(r, 3, 0.01), std::sqrt(0.25 + 0.0001) - 0.01, 1e-15);
  double zero[1] = {0};
  EXPECT_EQ(SmoothL2(zero, 1, 0.003), 0.0);
}

TEST_F(CostOnCabinet, MinimizeDistanceIsTheSmoothNormOfTheOffset) {
  Cost cost = Compile(R"(minimize_l2_distance_reward("palm", "yellow_cube", primary_reward=True))");
  const mjtNum* palm = SitePos("palm");
  const mjtNum* cube = Pos("yellow_cube");
  double d = std::sqrt(std::pow(palm[0] - cube[0], 2) + std::pow(palm[1] - cube[1], 2) +
                       std::pow(palm[2] - cube[2], 2));
  EXPECT_NEAR(cost.Evaluate(world_->data()), Smooth(d, 0.01), 1e-12);
  EXPECT_NEAR(cost.PrimaryCost(world_->data()), Smooth(d, 0.01), 1e-12);
}

TEST_F(CostOnCabinet, JointFractionTargetsTheCatalogueRange) {
  Cost cost = Compile(R"(set_joint_fraction_reward("wooden_cabinet", 0.5, primary_reward=True))");
  // Right door: closed 0, open 1.5 -> target 0.75 rad; the door starts closed.
  EXPECT_NEAR(cost.Evaluate(world_->data()), Smooth(0.75, 0.003), 1e-12);
  Cost left = Compile(R"(set_joint_fraction_reward("wooden_cabinet_left_door", 1, primary_reward=True))");
  EXPECT_NEAR(left.Evaluate(world_->data()), Smooth(1.5, 0.003), 1e-12);
}

TEST_F(CostOnCabinet, AllTheWayOpenOrClosedIsMetByAJointPastItButAFractionBetweenIsNot) {
  const Articulation* door = scene_->FindArticulation("wooden_cabinet_right_door");
  ASSERT_NE(door, nullptr);
  ASSERT_GT(door->open, door->closed);
  mjtNum* q = world_->data()->qpos + door->qpos_adr;
  Cost open = Compile(R"(set_joint_fraction_reward("wooden_cabinet_right_door", 1, primary_reward=True))");
  Cost shut = Compile(R"(set_joint_fraction_reward("wooden_cabinet_right_door", 0, primary_reward=True))");
  Cost half = Compile(R"(set_joint_fraction_reward("wooden_cabinet_right_door", 0.5, primary_reward=True))");
  const double mid = 0.5 * (door->open + door->closed);
  // Past the open position, further the same way: still fully open; short of it: not.
  *q = door->open + 0.1;
  EXPECT_EQ(open.Evaluate(world_->data()), 0.0);
  EXPECT_NEAR(shut.Evaluate(world_->data()), Smooth(door->open + 0.1 - door->closed, 0.003), 1e-12);
  EXPECT_NEAR(half.Evaluate(world_->data()), Smooth(door->open + 0.1 - mid, 0.003), 1e-12);
  *q = door->open - 0.1;
  EXPECT_NEAR(open.Evaluate(world_->data()), Smooth(0.1, 0.003), 1e-12);
  // Past the closed position, the other way: still fully closed; the fraction between is
  // two-sided.
  *q = door->closed - 0.05;
  EXPECT_EQ(shut.Evaluate(world_->data()), 0.0);
  EXPECT_NEAR(open.Evaluate(world_->data()), Smooth(door->open - door->closed + 0.05, 0.003), 1e-12);
  *q = mid - 0.1;
  EXPECT_NEAR(half.Evaluate(world_->data()), Smooth(0.1, 0.003), 1e-12);
  *q = mid + 0.1;
  EXPECT_NEAR(half.Evaluate(world_->data()), Smooth(0.1, 0.003), 1e-12);
}

TEST_F(CostOnCabinet, PushDistanceIsOneSided) {
  const double d0 = mju_dist3(Pos("yellow_cube"), Pos("wooden_cabinet"));
  Cost near = Compile(R"(maximize_l2_distance_reward("yellow_cube", "wooden_cabinet", distance=0.1, primary_reward=True))");
  EXPECT_EQ(near.Evaluate(world_->data()), 0.0);  // already farther than 0.1 m
  Cost far = Compile(R"(maximize_l2_distance_reward("yellow_cube", "wooden_cabinet", distance=1.0, primary_reward=True))");
  EXPECT_NEAR(far.Evaluate(world_->data()), Smooth(1.0 - d0, 0.01), 1e-12);
  // Unset: the current distance plus 0.3 m.
  Cost unset = Compile(R"(maximize_l2_distance_reward("yellow_cube", "wooden_cabinet", primary_reward=True))");
  EXPECT_NEAR(unset.Evaluate(world_->data()), Smooth(0.3, 0.01), 1e-12);
}

TEST_F(CostOnCabinet, LiftIsMeasuredFromTheStartHeight) {
  Cost cost = Compile(R"(lift("yellow_cube", 0.2, primary_reward=True))");
  EXPECT_NEAR(cost.Evaluate(world_->data()), Smooth(0.2, 0.01), 1e-12);
}

TEST_F(CostOnCabinet, StackTargetsTopOfTheOtherObject) {
  Cost cost = Compile(R"(stack_reward("yellow_cube", "red_block", primary_reward=True))");
  const mjtNum* a = Pos("yellow_cube");
  const mjtNum* b = Pos("red_block");
  double r[3] = {a[0] - b[0], a[1] - b[1], a[2] - (b[2] + 0.03 + 0.022)};
  EXPECT_NEAR(cost.Evaluate(world_->data()), SmoothL2(r, 3, 0.01), 1e-9);
}

TEST_F(CostOnCabinet, TotalIsTheSumOfTermsAndPerTermCostsAreReported) {
  Cost cost = Compile(R"(minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle")
set_joint_fraction_reward("wooden_cabinet", 1, primary_reward=True))");
  double per_term[2];
  double total = cost.Evaluate(world_->data(), per_term);
  EXPECT_NEAR(total, per_term[0] + per_term[1], 1e-15);
  EXPECT_NEAR(per_term[1], Smooth(1.5, 0.003), 1e-12);
  EXPECT_EQ(cost.primary_index(), 1);
}

}  // namespace
}  // namespace replan
