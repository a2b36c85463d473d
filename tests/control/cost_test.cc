// Cost terms against values computed by hand from the cabinet scene's state.
#include "replan/control/cost.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "replan/sim/frames.h"
#include "replan/sim/world.h"

namespace replan {
namespace {

class CostOnCabinet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = Scene::Load("cabinet").release(); }
  static void TearDownTestSuite() { delete scene_; }
  void SetUp() override { world_ = std::make_unique<World>(*scene_); }

  Cost Compile(const std::string& text) {
    ParseResult parsed = ParseRewardProgram(text, NamesOf(*scene_));
    EXPECT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
    return Cost::Compile(parsed.program(), *scene_, world_->data());
  }
  const mjtNum* Pos(const std::string& name) {
    return world_->data()->xpos + 3 * scene_->FindObject(name)->body_id;
  }
  const mjtNum* SitePos(const std::string& site) {
    return world_->data()->site_xpos + 3 * mj_name2id(scene_->model(), mjOBJ_SITE, site.c_str());
  }

  static Scene* scene_;
  std::unique_ptr<World> world_;
};
Scene* CostOnCabinet::scene_ = nullptr;

double Smooth(double r, double q) { return std::sqrt(r * r + q * q) - q; }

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

TEST_F(CostOnCabinet, ThePalmTakesTheFrameOfAGraspPart) {
  Cost handle = Compile(R"(minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle", primary_reward=True))");
  EXPECT_EQ(handle.grasp().frame_site, scene_->FindPoint("wooden_cabinet_right_handle")->id);
  Cost cube = Compile(R"(minimize_l2_distance_reward("palm", "yellow_cube", primary_reward=True))");
  EXPECT_EQ(cube.grasp().frame_site, -1);  // top-down
  EXPECT_EQ(cube.grasp().align_body, -1);  // with the action's yaw: nothing is carried
}

// The reference solution's place: grasp the cube, bring it inside the cabinet.
constexpr char kPlaceTheCubeInside[] = R"(minimize_l2_distance_reward("palm", "yellow_cube")
minimize_l2_distance_reward("yellow_cube", "wooden_cabinet_inside", primary_reward=True))";

TEST_F(CostOnCabinet, ACarriedBoxIsGraspedAcrossTheFacesThatFitTheOpenFingers) {
  Cost cube = Compile(kPlaceTheCubeInside);
  EXPECT_EQ(cube.grasp().align_body, -1);  // no carry shaping yet: free yaw
  ASSERT_TRUE(cube.AddCarryShaping(*scene_));
  HandMode g = cube.grasp();
  EXPECT_EQ(g.frame_site, -1);
  EXPECT_EQ(g.align_body, scene_->FindObject("yellow_cube")->body_id);
  EXPECT_DOUBLE_EQ(g.yaw_period_rad, M_PI / 2);  // a 6 cm cube fits either way
  // The 40 cm block only fits across its 4.4 cm width (its y axis is the long one): the fingers
  // close along the body's x axis, so the palm yaw is the body's plus a quarter turn.
  Cost block = Compile(R"(minimize_l2_distance_reward("palm", "red_block")
minimize_l2_distance_reward("red_block", "wooden_cabinet_inside", primary_reward=True))");
  ASSERT_TRUE(block.AddCarryShaping(*scene_));
  EXPECT_EQ(block.grasp().align_body, scene_->FindObject("red_block")->body_id);
  EXPECT_DOUBLE_EQ(block.grasp().yaw_offset_rad, M_PI / 2);
  EXPECT_DOUBLE_EQ(block.grasp().yaw_period_rad, M_PI);
}

TEST_F(CostOnCabinet, ACarriedCubeIsGraspedWithTheFingersClosingAlongTheWayItGoes) {
  // To a point with no declared way in: along the straight line from the cube to it.
  Cost cube = Compile(R"(minimize_l2_distance_reward("palm", "yellow_cube")
minimize_l2_distance_reward("yellow_cube", "red_block", primary_reward=True))");
  ASSERT_TRUE(cube.AddCarryShaping(*scene_));
  EXPECT_FALSE(cube.grasp().has_preferred_yaw);  // without a state, no direction
  const HandMode g = cube.grasp(world_->data());
  ASSERT_TRUE(g.has_preferred_yaw);
  const mjtNum* from = Pos("yellow_cube");
  const mjtNum* to = Pos("red_block");
  const double way = std::atan2(to[1] - from[1], to[0] - from[0]);
  // The fingers close along the palm's y axis, a quarter turn from its yaw (modulo a half turn).
  EXPECT_NEAR(std::remainder(g.preferred_yaw_rad - M_PI / 2 - way, M_PI), 0.0, 1e-9);
}

TEST_F(CostOnCabinet, ACarriedCubeLinesUpWithTheCabinetsOpeningBeforeGoingIn) {
  Cost place = Compile(kPlaceTheCubeInside);
  ASSERT_TRUE(place.AddCarryShaping(*scene_));
  const int entry = place.carry().entry_term;
  ASSERT_GE(entry, 0);
  mjData* d = world_->data();
  mjtNum* cube = d->xpos + 3 * scene_->FindObject("yellow_cube")->body_id;
  const mjtNum* inside = SitePos("wooden_cabinet_inside");
  auto cost_with_cube_at = [&](double x, double y) {
    cube[0] = x, cube[1] = y;
    return place.UnweightedTermCost(d, entry);
  };
  // In front of the cabinet (the way in is +x), beside the opening: the sideways offset.
  EXPECT_NEAR(cost_with_cube_at(inside[0] - 0.25, inside[1] + 0.3), Smooth(0.3, 0.01), 1e-9);
  // Lined up with it, nearer or farther: nothing.
  EXPECT_NEAR(cost_with_cube_at(inside[0] - 0.25, inside[1]), 0, 1e-12);
  EXPECT_NEAR(cost_with_cube_at(inside[0] - 0.10, inside[1]), 0, 1e-12);
  // Through the opening: free to settle anywhere inside.
  EXPECT_EQ(cost_with_cube_at(inside[0] - 0.02, inside[1] + 0.05), 0);
  // A target that declares no way in (the red block) gets no such term.
  Cost onto = Compile(R"(minimize_l2_distance_reward("palm", "yellow_cube")
minimize_l2_distance_reward("yellow_cube", "red_block", primary_reward=True))");
  ASSERT_TRUE(onto.AddCarryShaping(*scene_));
  EXPECT_EQ(onto.carry().entry_term, -1);
}

TEST_F(CostOnCabinet, ThePalmComesToACubeFromAbove) {
  Cost place = Compile(kPlaceTheCubeInside);
  ASSERT_TRUE(place.AddCarryShaping(*scene_));
  const int reach = place.carry().reach_term;
  ASSERT_GE(reach, 0);
  mjData* d = world_->data();
  mjtNum* palm = d->site_xpos + 3 * scene_->robot().palm_site;
  const mjtNum* cube = Pos("yellow_cube");
  auto cost_with_palm_at = [&](double dx, double dz) {
    palm[0] = cube[0] + dx, palm[1] = cube[1], palm[2] = cube[2] + dz;
    return place.UnweightedTermCost(d, reach);
  };
  // Level with the 6 cm cube and 8 cm beside it: its height under 3 + 1.5 + 1.5 cm above it.
  EXPECT_NEAR(cost_with_palm_at(0.08, 0), Smooth(0.06, 0.01), 1e-9);
  // High enough beside it, or right over it at any height: nothing.
  EXPECT_EQ(cost_with_palm_at(0.08, 0.07), 0);
  EXPECT_EQ(cost_with_palm_at(0.01, 0), 0);
  // On open ground the servo keeps the open hand up off the cube's middle (or turned from its
  // faces) only until the fingertips are down past its top.
  EXPECT_FALSE(place.carry().walled);
  const HandMode hand = place.grasp(d);
  EXPECT_EQ(hand.descend_body, scene_->FindObject("yellow_cube")->body_id);
  EXPECT_NEAR(hand.descend_height_m, 0.06, 1e-9);
  EXPECT_NEAR(hand.descend_above_m, 0.045, 1e-9);     // half its 6 cm, fingertips 1.5 cm down
  EXPECT_NEAR(hand.descend_within_y_m, 0.004, 1e-9);  // 0.4 of the fingers' 1 cm clearance
  EXPECT_NEAR(hand.descend_half_m[0], 0.03, 1e-9);
  // A part reached along its frame (a block's end from the side) gets no such term.
  Cost remove = Compile(R"(minimize_l2_distance_reward("palm", "red_block_right_side")
maximize_l2_distance_reward("red_block_right_side", "wooden_cabinet_right_handle", distance=0.45, primary_reward=True))");
  ASSERT_TRUE(remove.AddCarryShaping(*scene_, world_->data()));
  EXPECT_EQ(remove.carry().reach_term, -1);
  EXPECT_EQ(remove.carry().lift_term, -1);  // nor is it lifted: it may sit in a slot
  EXPECT_EQ(remove.carry().support_term, -1);
}

TEST_F(CostOnCabinet, TheShapingSettingsSetTheTermsAndTheHand) {
  CarryShapingSettings settings;
  settings.clearance_m = 0.12;
  settings.reach_clearance_m = 0.03;
  settings.descend_within_fraction = 0.5;
  settings.descend_slope = 2.0;
  Cost place = Compile(kPlaceTheCubeInside);
  ASSERT_TRUE(place.AddCarryShaping(*scene_, nullptr, settings));
  ASSERT_GE(place.carry().clearance_term, 0);
  EXPECT_DOUBLE_EQ(place.terms()[place.carry().clearance_term].target, 0.12);
  ASSERT_GE(place.carry().reach_term, 0);
  // Half the 6 cm cube, the fingertips 1.5 cm below the palm, and the clearance.
  EXPECT_NEAR(place.terms()[place.carry().reach_term].target, 0.03 + 0.015 + 0.03, 1e-12);
  const HandMode hand = place.grasp(world_->data());
  EXPECT_NEAR(hand.descend_height_m, 0.075, 1e-9);
  EXPECT_NEAR(hand.descend_within_y_m, 0.005, 1e-9);  // 0.5 of the fingers' 1 cm clearance
  EXPECT_DOUBLE_EQ(hand.descend_slope, 2.0);
}

TEST_F(CostOnCabinet, ACubeGoesIntoTheCabinetAlongTheWayItsInsideIsEntered) {
  // The inside declares `enter: x`: through the front, along world +x, whatever the diagonal
  // from the cube to the inside's point.
  Cost place = Compile(kPlaceTheCubeInside);
  ASSERT_TRUE(place.AddCarryShaping(*scene_));
  const mjtNum* from = Pos("yellow_cube");
  const mjtNum* to = SitePos("wooden_cabinet_inside");
  ASSERT_GT(std::abs(std::atan2(to[1] - from[1], to[0] - from[0])), 0.2);  // a real diagonal
  const HandMode g = place.grasp(world_->data());
  ASSERT_TRUE(g.has_preferred_yaw);
  EXPECT_NEAR(std::remainder(g.preferred_yaw_rad - M_PI / 2, M_PI), 0.0, 1e-9);
  // Taken out again: the same line, the other way.
  Cost out = Compile(R"(minimize_l2_distance_reward("palm", "yellow_cube")
maximize_l2_distance_reward("yellow_cube", "wooden_cabinet_inside", primary_reward=True))");
  ASSERT_TRUE(out.AddCarryShaping(*scene_));
  EXPECT_NEAR(std::remainder(out.grasp(world_->data()).preferred_yaw_rad - M_PI / 2, M_PI), 0.0,
              1e-9);
}

// The palm yaw `g` prefers, as the body axis its fingers close along: 0 (x) or 1 (y).
int ClosingAxis(const HandMode& g, const mjData* d, int body) {
  const double body_yaw = FloorYaw(d->xmat + 9 * body);
  // The fingers close along the palm's y axis, a quarter turn from its yaw.
  const double across_x = std::abs(std::remainder(g.preferred_yaw_rad - M_PI / 2 - body_yaw, M_PI));
  return across_x < M_PI / 4 ? 0 : 1;
}

// The red cube and the crate, and the take-out program that lifts the cube out of it.
class CostOnCubesCrate : public ::testing::Test {
 protected:
  CostOnCubesCrate()
      : scene_(Scene::Load("cubes_crate")),
        world_(*scene_),
        cube_(*scene_->FindObject("red_cube")),
        crate_(*scene_->FindObject("crate")) {}

  // Puts the cube in the crate, `offset` (m) off its middle along the crate's axis `axis`, at
  // the crate's yaw.
  void PutTheCubeInTheCrate(double offset, int axis) {
    mjData* d = world_.data();
    mj_kinematics(scene_->model(), d);
    const int inside = mj_name2id(scene_->model(), mjOBJ_SITE, "crate_inside");
    const mjtNum* at = d->site_xpos + 3 * inside;
    const mjtNum* rot = d->xmat + 9 * crate_.body_id;
    mjtNum* q = d->qpos + cube_.free_qpos_adr;
    for (int i = 0; i < 3; ++i) q[i] = at[i] + offset * rot[3 * i + axis];
    for (int i = 0; i < 4; ++i) q[3 + i] = d->qpos[crate_.free_qpos_adr + 3 + i];
    mj_forward(scene_->model(), d);
  }

  Cost CompileTakeOut() {
    ParseResult parsed = ParseRewardProgram(R"(minimize_l2_distance_reward("palm", "red_cube")
maximize_l2_distance_reward("red_cube", "crate", distance=0.25, primary_reward=True))",
                                            NamesOf(*scene_));
    EXPECT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
    Cost cost = Cost::Compile(parsed.program(), *scene_, world_.data());
    EXPECT_TRUE(cost.AddCarryShaping(*scene_, world_.data()));
    return cost;
  }

  std::unique_ptr<Scene> scene_;
  World world_;
  const SceneObject& cube_;
  const SceneObject& crate_;
};

TEST_F(CostOnCubesCrate, ACubeAgainstACratesWallIsGraspedAcrossTheFacesWithRoom) {
  const mjData* d = world_.data();
  // The cube in the crate, 2.4 cm off its middle along `axis` of the crate (and the cube).
  auto take_out_from = [&](int axis) {
    PutTheCubeInTheCrate(0.024, axis);
    return CompileTakeOut().grasp(d);
  };
  // Between the cube and the near wall is 1 mm; an open finger's outside stands 2.4 cm beyond
  // the cube's face. The fingers close along the other axis, whatever the way out.
  const HandMode off_y = take_out_from(1);
  ASSERT_TRUE(off_y.has_preferred_yaw);
  EXPECT_EQ(ClosingAxis(off_y, d, cube_.body_id), 0);
  const HandMode off_x = take_out_from(0);
  ASSERT_TRUE(off_x.has_preferred_yaw);
  EXPECT_EQ(ClosingAxis(off_x, d, cube_.body_id), 1);
}

TEST_F(CostOnCubesCrate, TheOpenHandComesDownOnACubeInTheCrateOnlyOverIt) {
  mjData* d = world_.data();
  // Where the cube starts, out of the crate: no walls, no floor under the hand.
  mj_forward(scene_->model(), d);
  EXPECT_FALSE(CompileTakeOut().carry().walled);
  // In the middle of the crate.
  PutTheCubeInTheCrate(0, 0);
  const Cost cost = CompileTakeOut();
  ASSERT_TRUE(cost.carry().walled);
  const HandMode hand = cost.grasp(d);
  EXPECT_EQ(hand.descend_body, cube_.body_id);
  EXPECT_NEAR(hand.descend_height_m, 0.06, 1e-9);  // half its 6 cm, fingertips 1.5, 1.5 clear
  EXPECT_GT(hand.descend_within_y_m, 0.002);       // the fingers clear its faces by 1 cm
  EXPECT_LT(hand.descend_within_y_m, 0.01);
  // Between walls it holds at any height: the hand comes down there only over the cube.
  EXPECT_EQ(hand.descend_above_m, std::numeric_limits<double>::lowest());
  // The reach term is measured along the palm's axes there: 2.5 cm off across the closing axis
  // (the palm's y) a finger would land on the cube, and that costs the full deficit; 2.5 cm off
  // along the fingers' width (the palm's x) they still come down beside it, for less.
  const int reach = cost.carry().reach_term;
  ASSERT_GE(reach, 0);
  mjtNum* palm = d->site_xpos + 3 * scene_->robot().palm_site;
  const mjtNum* rot = d->site_xmat + 9 * scene_->robot().palm_site;
  const mjtNum* c = d->xpos + 3 * cube_.body_id;
  auto cost_with_palm_off = [&](double along_x, double along_y) {
    for (int i = 0; i < 2; ++i) palm[i] = c[i] + along_x * rot[3 * i] + along_y * rot[3 * i + 1];
    palm[2] = c[2];
    return cost.UnweightedTermCost(d, reach);
  };
  const double full = cost_with_palm_off(0.08, 0);
  EXPECT_GT(full, 0);
  EXPECT_NEAR(cost_with_palm_off(0, 0.025), full, 1e-9);
  EXPECT_LT(cost_with_palm_off(0.025, 0), full);
  EXPECT_EQ(cost_with_palm_off(0.01, 0.003), 0);
}

TEST(CostOnKitchen, ACarriedObjectsTopDownHandleKeepsTheHandPointingDown) {
  auto scene = Scene::Load("kitchen");
  World world(*scene);
  auto compile = [&](const std::string& text) {
    ParseResult parsed = ParseRewardProgram(text, NamesOf(*scene));
    EXPECT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
    return Cost::Compile(parsed.program(), *scene, world.data());
  };
  const int handle = mj_name2id(scene->model(), mjOBJ_SITE, "blue_kettle_handle");
  // Only reaching the handle: the hand takes the handle's frame.
  Cost reach = compile(R"(minimize_l2_distance_reward("palm", "blue_kettle_handle", primary_reward=True))");
  reach.AddCarryShaping(*scene);
  EXPECT_EQ(reach.grasp().frame_site, handle);
  // Carrying the kettle by it: top-down, the fingers closing along the handle frame's y axis,
  // which is the kettle body's y axis (yaw offset 0, symmetric under a half turn).
  Cost carry = compile(R"(minimize_l2_distance_reward("palm", "blue_kettle_handle")
maximize_l2_distance_reward("blue_kettle", "microwave_handle", primary_reward=True))");
  ASSERT_TRUE(carry.AddCarryShaping(*scene));
  Cost lifted = compile(R"(minimize_l2_distance_reward("palm", "blue_kettle_handle")
maximize_l2_distance_reward("blue_kettle", "microwave_handle", primary_reward=True))");
  const HandMode g = carry.grasp();
  EXPECT_EQ(g.frame_site, -1);
  EXPECT_EQ(g.align_body, scene->FindObject("blue_kettle")->body_id);
  EXPECT_NEAR(std::remainder(g.yaw_offset_rad, M_PI), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(g.yaw_period_rad, M_PI);
  EXPECT_EQ(carry.carry().lift_term, -1);  // no start state, no lift
  // Given the state it starts from, it travels 3 cm above its start height.
  ASSERT_TRUE(lifted.AddCarryShaping(*scene, world.data()));
  const int lift = lifted.carry().lift_term;
  ASSERT_GE(lift, 0);
  mjData* d = world.data();
  mjtNum* q = d->qpos + scene->FindObject("blue_kettle")->free_qpos_adr;
  const mjtNum start[3] = {q[0], q[1], q[2]};
  auto lift_cost = [&](double dx, double dz) {
    q[0] = start[0] + dx, q[2] = start[2] + dz;
    mj_kinematics(scene->model(), d);
    return lifted.UnweightedTermCost(d, lift);
  };
  EXPECT_NEAR(lift_cost(0, 0), Smooth(0.03, 0.01), 1e-9);        // where it stands
  EXPECT_NEAR(lift_cost(0.30, 0.01), Smooth(0.02, 0.01), 1e-9);  // dragged 30 cm, 1 cm up
  EXPECT_EQ(lift_cost(0.30, 0.03), 0);                           // carried
  // And kept over the counter it stands on, its centre at least its own half-size (or as far
  // as it started, if less) inside the top's edges: nothing where it starts, 5 cm closer to
  // the front edge its distance past that margin.
  const int over = lifted.carry().support_term;
  ASSERT_GE(over, 0);
  const int counter = mj_name2id(scene->model(), mjOBJ_GEOM, "counter_block");
  EXPECT_EQ(lifted.terms()[over].support_geom, counter);
  const double front = d->geom_xpos[3 * counter] - scene->model()->geom_size[3 * counter];
  const double margin = lifted.terms()[over].target;
  EXPECT_GE(margin, 0.075);  // the kettle's body is 7.5 cm in radius
  EXPECT_LE(margin, start[0] - front + 1e-9);
  auto support_cost = [&](double x) {
    q[0] = x, q[2] = start[2];
    mj_kinematics(scene->model(), d);
    return lifted.UnweightedTermCost(d, over);
  };
  EXPECT_EQ(support_cost(start[0] + 0.05), 0);
  EXPECT_NEAR(support_cost(front + margin - 0.05), Smooth(0.05, 0.01), 1e-9);
  // A door's handle (a fixed object) keeps its frame.
  Cost door = compile(R"(minimize_l2_distance_reward("palm", "microwave_handle")
set_joint_fraction_reward("microwave", 1, primary_reward=True))");
  door.AddCarryShaping(*scene);
  EXPECT_EQ(door.grasp().frame_site, mj_name2id(scene->model(), mjOBJ_SITE, "microwave_handle"));
}

}  // namespace
}  // namespace replan
