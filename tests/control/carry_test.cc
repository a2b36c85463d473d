// The carry's plan: the hand for a program, and the shaping terms of a carry against values
// worked out by hand from the scenes' states.
#include "replan/control/carry/carry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "replan/sim/arm_controller.h"
#include "replan/sim/frames.h"
#include "replan/sim/world.h"

#include "cabinet_fixture.h"

namespace replan {
namespace {

class CarryOnCabinet : public CabinetFixture {
 protected:
  // The plan of `cost` without the carry's shaping (how the program alone holds the hand).
  CarryPlan Unshaped(Cost& cost) { return CarryPlan(cost, *scene_, nullptr, {}, /*shape=*/false); }
};

TEST_F(CarryOnCabinet, ThePalmTakesTheFrameOfAGraspPart) {
  Cost handle = Compile(R"(minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle", primary_reward=True))");
  EXPECT_EQ(Unshaped(handle).grasp().frame_site,
            scene_->FindPoint("wooden_cabinet_right_handle")->id);
  Cost cube = Compile(R"(minimize_l2_distance_reward("palm", "yellow_cube", primary_reward=True))");
  EXPECT_EQ(Unshaped(cube).grasp().frame_site, -1);  // top-down
  EXPECT_EQ(Unshaped(cube).grasp().align_body, -1);  // with the action's yaw: nothing is carried
}

// The reference solution's place: grasp the cube, bring it inside the cabinet.
constexpr char kPlaceTheCubeInside[] = R"(minimize_l2_distance_reward("palm", "yellow_cube")
minimize_l2_distance_reward("yellow_cube", "wooden_cabinet_inside", primary_reward=True))";

TEST_F(CarryOnCabinet, ACarriedBoxIsGraspedAcrossTheFacesThatFitTheOpenFingers) {
  Cost cube = Compile(kPlaceTheCubeInside);
  EXPECT_EQ(Unshaped(cube).grasp().align_body, -1);  // no carry shaping: free yaw
  const CarryPlan cube_plan(cube, *scene_);
  ASSERT_TRUE(cube_plan.active());
  HandMode g = cube_plan.grasp();
  EXPECT_EQ(g.frame_site, -1);
  EXPECT_EQ(g.align_body, scene_->FindObject("yellow_cube")->body_id);
  EXPECT_DOUBLE_EQ(g.yaw_period_rad, M_PI / 2);  // a 6 cm cube fits either way
  // The 40 cm block only fits across its 4.4 cm width (its y axis is the long one): the fingers
  // close along the body's x axis, so the palm yaw is the body's plus a quarter turn.
  Cost block = Compile(R"(minimize_l2_distance_reward("palm", "red_block")
minimize_l2_distance_reward("red_block", "wooden_cabinet_inside", primary_reward=True))");
  const CarryPlan block_plan(block, *scene_);
  ASSERT_TRUE(block_plan.active());
  EXPECT_EQ(block_plan.grasp().align_body, scene_->FindObject("red_block")->body_id);
  EXPECT_DOUBLE_EQ(block_plan.grasp().yaw_offset_rad, M_PI / 2);
  EXPECT_DOUBLE_EQ(block_plan.grasp().yaw_period_rad, M_PI);
}

TEST_F(CarryOnCabinet, ACarriedCubeIsGraspedWithTheFingersClosingAlongTheWayItGoes) {
  // To a point with no declared way in: along the straight line from the cube to it.
  Cost cube = Compile(R"(minimize_l2_distance_reward("palm", "yellow_cube")
minimize_l2_distance_reward("yellow_cube", "red_block", primary_reward=True))");
  const CarryPlan cube_plan(cube, *scene_);
  ASSERT_TRUE(cube_plan.active());
  EXPECT_FALSE(cube_plan.grasp().has_preferred_yaw);  // without a state, no direction
  const HandMode g = cube_plan.grasp(world_->data());
  ASSERT_TRUE(g.has_preferred_yaw);
  const mjtNum* from = Pos("yellow_cube");
  const mjtNum* to = Pos("red_block");
  const double way = std::atan2(to[1] - from[1], to[0] - from[0]);
  // The fingers close along the palm's y axis, a quarter turn from its yaw (modulo a half turn).
  EXPECT_NEAR(std::remainder(g.preferred_yaw_rad - M_PI / 2 - way, M_PI), 0.0, 1e-9);
}

TEST_F(CarryOnCabinet, ACarriedCubeLinesUpWithTheCabinetsOpeningBeforeGoingIn) {
  Cost place = Compile(kPlaceTheCubeInside);
  const CarryPlan place_plan(place, *scene_);
  ASSERT_TRUE(place_plan.active());
  const int entry = place_plan.carry().entry_term;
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
  const CarryPlan onto_plan(onto, *scene_);
  ASSERT_TRUE(onto_plan.active());
  EXPECT_EQ(onto_plan.carry().entry_term, -1);
}

TEST_F(CarryOnCabinet, ThePalmComesToACubeFromAbove) {
  Cost place = Compile(kPlaceTheCubeInside);
  const CarryPlan place_plan(place, *scene_);
  ASSERT_TRUE(place_plan.active());
  const int reach = place_plan.carry().reach_term;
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
  EXPECT_FALSE(place_plan.carry().walled);
  const HandMode hand = place_plan.grasp(d);
  EXPECT_EQ(hand.descend_body, scene_->FindObject("yellow_cube")->body_id);
  EXPECT_NEAR(hand.descend_height_m, 0.06, 1e-9);
  EXPECT_NEAR(hand.descend_above_m, 0.045, 1e-9);     // half its 6 cm, fingertips 1.5 cm down
  EXPECT_NEAR(hand.descend_within_y_m, 0.004, 1e-9);  // 0.4 of the fingers' 1 cm clearance
  EXPECT_NEAR(hand.descend_half_m[0], 0.03, 1e-9);
  // A part reached along its frame (a block's end from the side) gets no such term.
  Cost remove = Compile(R"(minimize_l2_distance_reward("palm", "red_block_right_side")
maximize_l2_distance_reward("red_block_right_side", "wooden_cabinet_right_handle", distance=0.45, primary_reward=True))");
  const CarryPlan remove_plan(remove, *scene_, world_->data());
  ASSERT_TRUE(remove_plan.active());
  EXPECT_EQ(remove_plan.carry().reach_term, -1);
  EXPECT_EQ(remove_plan.carry().lift_term, -1);  // nor is it lifted: it may sit in a slot
  EXPECT_EQ(remove_plan.carry().support_term, -1);
}

TEST_F(CarryOnCabinet, TheShapingSettingsSetTheTermsAndTheHand) {
  CarryShapingSettings settings;
  settings.clearance_m = 0.12;
  settings.reach_clearance_m = 0.03;
  settings.descend_within_fraction = 0.5;
  settings.descend_slope = 2.0;
  Cost place = Compile(kPlaceTheCubeInside);
  const CarryPlan place_plan(place, *scene_, nullptr, settings);
  ASSERT_TRUE(place_plan.active());
  ASSERT_GE(place_plan.carry().clearance_term, 0);
  EXPECT_DOUBLE_EQ(place.terms()[place_plan.carry().clearance_term].target, 0.12);
  ASSERT_GE(place_plan.carry().reach_term, 0);
  // Half the 6 cm cube, the fingertips 1.5 cm below the palm, and the clearance.
  EXPECT_NEAR(place.terms()[place_plan.carry().reach_term].target, 0.03 + 0.015 + 0.03, 1e-12);
  const HandMode hand = place_plan.grasp(world_->data());
  EXPECT_NEAR(hand.descend_height_m, 0.075, 1e-9);
  EXPECT_NEAR(hand.descend_within_y_m, 0.005, 1e-9);  // 0.5 of the fingers' 1 cm clearance
  EXPECT_DOUBLE_EQ(hand.descend_slope, 2.0);
}

TEST_F(CarryOnCabinet, ACubeGoesIntoTheCabinetAlongTheWayItsInsideIsEntered) {
  // The inside declares `enter: x`: through the front, along world +x, whatever the diagonal
  // from the cube to the inside's point.
  Cost place = Compile(kPlaceTheCubeInside);
  const CarryPlan place_plan(place, *scene_);
  ASSERT_TRUE(place_plan.active());
  const mjtNum* from = Pos("yellow_cube");
  const mjtNum* to = SitePos("wooden_cabinet_inside");
  ASSERT_GT(std::abs(std::atan2(to[1] - from[1], to[0] - from[0])), 0.2);  // a real diagonal
  const HandMode g = place_plan.grasp(world_->data());
  ASSERT_TRUE(g.has_preferred_yaw);
  EXPECT_NEAR(std::remainder(g.preferred_yaw_rad - M_PI / 2, M_PI), 0.0, 1e-9);
  // Taken out again: the same line, the other way.
  Cost out = Compile(R"(minimize_l2_distance_reward("palm", "yellow_cube")
maximize_l2_distance_reward("yellow_cube", "wooden_cabinet_inside", primary_reward=True))");
  const CarryPlan out_plan(out, *scene_);
  ASSERT_TRUE(out_plan.active());
  EXPECT_NEAR(std::remainder(out_plan.grasp(world_->data()).preferred_yaw_rad - M_PI / 2, M_PI), 0.0,
              1e-9);
}

TEST_F(CarryOnCabinet, ACubeGoesIntoATallCabinetHeldFromAbove) {
  // The wooden cabinet's inside has 45 cm above it: room for a hand pointing down and its wrist.
  Cost place = Compile(kPlaceTheCubeInside);
  const CarryPlan plan(place, *scene_, world_->data());
  ASSERT_TRUE(plan.active());
  EXPECT_FALSE(plan.carry().from_side);
  EXPECT_EQ(plan.carry().entry_gate_term, -1);  // the hand's narrow side leads, held from above
  EXPECT_GE(plan.carry().reach_term, 0);
  EXPECT_FALSE(plan.grasp(world_->data()).has_side_approach);
}

// The palm yaw `g` prefers, as the body axis its fingers close along: 0 (x) or 1 (y).
int ClosingAxis(const HandMode& g, const mjData* d, int body) {
  const double body_yaw = FloorYaw(d->xmat + 9 * body);
  // The fingers close along the palm's y axis, a quarter turn from its yaw.
  const double across_x = std::abs(std::remainder(g.preferred_yaw_rad - M_PI / 2 - body_yaw, M_PI));
  return across_x < M_PI / 4 ? 0 : 1;
}

// The red cube and the crate, and the take-out program that lifts the cube out of it.
class CarryOnCubesCrate : public ::testing::Test {
 protected:
  CarryOnCubesCrate()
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

  // The cost and the carry plan made from it (which refers to it).
  struct Planned {
    std::unique_ptr<Cost> cost;
    std::unique_ptr<CarryPlan> plan;
  };
  Planned CompileTakeOut() {
    ParseResult parsed = ParseRewardProgram(R"(minimize_l2_distance_reward("palm", "red_cube")
maximize_l2_distance_reward("red_cube", "crate", distance=0.25, primary_reward=True))",
                                            NamesOf(*scene_));
    EXPECT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
    Planned out;
    out.cost = std::make_unique<Cost>(Cost::Compile(parsed.program(), *scene_, world_.data()));
    out.plan = std::make_unique<CarryPlan>(*out.cost, *scene_, world_.data());
    EXPECT_TRUE(out.plan->active());
    return out;
  }

  std::unique_ptr<Scene> scene_;
  World world_;
  const SceneObject& cube_;
  const SceneObject& crate_;
};

TEST_F(CarryOnCubesCrate, ACubeAgainstACratesWallIsGraspedAcrossTheFacesWithRoom) {
  const mjData* d = world_.data();
  // The cube in the crate, 2.4 cm off its middle along `axis` of the crate (and the cube).
  auto take_out_from = [&](int axis) {
    PutTheCubeInTheCrate(0.024, axis);
    return CompileTakeOut().plan->grasp(d);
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

TEST_F(CarryOnCubesCrate, AStackIsCarriedOntoTheOtherCubesTopAsAPlaceIs) {
  // stack_reward alone, with the palm sent to the cube: the cube is grasped from above and
  // carried, kept above the red cube until over it.
  ParseResult parsed = ParseRewardProgram(R"(minimize_l2_distance_reward("palm", "yellow_cube")
stack_reward("yellow_cube", "red_cube", primary_reward=True))",
                                          NamesOf(*scene_));
  ASSERT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
  Cost cost = Cost::Compile(parsed.program(), *scene_, world_.data());
  const CarryPlan plan(cost, *scene_, world_.data());
  ASSERT_TRUE(plan.active());
  EXPECT_EQ(plan.carry().object, static_cast<int>(scene_->FindObject("yellow_cube") -
                                                  scene_->objects().data()));
  EXPECT_EQ(plan.carry().carry_term, 1);
  EXPECT_GE(plan.carry().clearance_term, 0);
  EXPECT_GE(plan.carry().reach_term, 0);
  EXPECT_EQ(plan.grasp(world_.data()).align_body, scene_->FindObject("yellow_cube")->body_id);
  // Kept with its bottom 3 cm over the red cube's top until within a third of the red cube's
  // half size of its middle: 2 cm off, level with the red cube's top, it pays for it.
  const CostTerm& clearance = cost.terms()[plan.carry().clearance_term];
  EXPECT_NEAR(clearance.target, 0.03 + 0.03 + 0.03, 1e-9);
  EXPECT_NEAR(clearance.far_m, 0.03, 1e-9);
  EXPECT_NEAR(clearance.near_m, 0.01, 1e-9);
  mjData* d = world_.data();
  const SceneObject& red = *scene_->FindObject("red_cube");
  mjtNum* q = d->qpos + scene_->FindObject("yellow_cube")->free_qpos_adr;
  const mjtNum* r = d->xpos + 3 * red.body_id;
  auto clearance_cost = [&](double dx, double dz) {
    q[0] = r[0] + dx, q[1] = r[1], q[2] = r[2] + dz;
    mj_kinematics(scene_->model(), d);
    return cost.UnweightedTermCost(d, plan.carry().clearance_term);
  };
  EXPECT_GT(clearance_cost(0.02, 0.06), 0);   // beside the red cube's top edge
  EXPECT_EQ(clearance_cost(0.005, 0.06), 0);  // over its middle: may come down
  EXPECT_EQ(clearance_cost(0.04, 0.09), 0);   // high enough anywhere
}

TEST_F(CarryOnCubesCrate, TheOpenHandComesDownOnACubeInTheCrateOnlyOverIt) {
  mjData* d = world_.data();
  // Where the cube starts, out of the crate: no walls, no floor under the hand.
  mj_forward(scene_->model(), d);
  EXPECT_FALSE(CompileTakeOut().plan->carry().walled);
  // In the middle of the crate.
  PutTheCubeInTheCrate(0, 0);
  const Planned take_out = CompileTakeOut();
  const Cost& cost = *take_out.cost;
  ASSERT_TRUE(take_out.plan->carry().walled);
  const HandMode hand = take_out.plan->grasp(d);
  EXPECT_EQ(hand.descend_body, cube_.body_id);
  EXPECT_NEAR(hand.descend_height_m, 0.06, 1e-9);  // half its 6 cm, fingertips 1.5, 1.5 clear
  EXPECT_GT(hand.descend_within_y_m, 0.002);       // the fingers clear its faces by 1 cm
  EXPECT_LT(hand.descend_within_y_m, 0.01);
  // Between walls it holds at any height: the hand comes down there only over the cube.
  EXPECT_EQ(hand.descend_above_m, std::numeric_limits<double>::lowest());
  // The reach term is measured along the palm's axes there: 2.5 cm off across the closing axis
  // (the palm's y) a finger would land on the cube, and that costs the full deficit; 2.5 cm off
  // along the fingers' width (the palm's x) they still come down beside it, for less.
  const int reach = take_out.plan->carry().reach_term;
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

TEST(CarryOnKitchen, ACarriedObjectsTopDownHandleKeepsTheHandPointingDown) {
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
  const CarryPlan reach_plan(reach, *scene);
  EXPECT_EQ(reach_plan.grasp().frame_site, handle);
  // Carrying the kettle by it: top-down, the fingers closing along the handle frame's y axis,
  // which is the kettle body's y axis (yaw offset 0, symmetric under a half turn).
  Cost carry = compile(R"(minimize_l2_distance_reward("palm", "blue_kettle_handle")
maximize_l2_distance_reward("blue_kettle", "microwave_handle", primary_reward=True))");
  const CarryPlan carry_plan(carry, *scene);
  ASSERT_TRUE(carry_plan.active());
  Cost lifted = compile(R"(minimize_l2_distance_reward("palm", "blue_kettle_handle")
maximize_l2_distance_reward("blue_kettle", "microwave_handle", primary_reward=True))");
  const HandMode g = carry_plan.grasp();
  EXPECT_EQ(g.frame_site, -1);
  EXPECT_EQ(g.align_body, scene->FindObject("blue_kettle")->body_id);
  EXPECT_NEAR(std::remainder(g.yaw_offset_rad, M_PI), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(g.yaw_period_rad, M_PI);
  EXPECT_EQ(carry_plan.carry().lift_term, -1);  // no start state, no lift
  // Given the state it starts from, it travels 3 cm above its start height.
  const CarryPlan lifted_plan(lifted, *scene, world.data());
  ASSERT_TRUE(lifted_plan.active());
  const int lift = lifted_plan.carry().lift_term;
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
  const int over = lifted_plan.carry().support_term;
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
  const CarryPlan door_plan(door, *scene);
  EXPECT_EQ(door_plan.grasp().frame_site, mj_name2id(scene->model(), mjOBJ_SITE, "microwave_handle"));
}

TEST(CarryOnSmallCabinet, AnObjectHeldFromTheSideStaysOutOfTheOpeningUntilLinedUpWithIt) {
  // The small cabinet faces the arm, turned 0.45 rad; the apple starts beside its front. Held
  // from the side, the hand's body is about 20 cm across the way in and the opening 24 cm.
  auto scene = Scene::Load("small_cabinet");
  World world(*scene);
  mjData* d = world.data();
  const mjModel* m = scene->model();
  mj_kinematics(m, d);
  ParseResult parsed = ParseRewardProgram(R"(minimize_l2_distance_reward("palm", "green_apple")
minimize_l2_distance_reward("green_apple", "hinge_cabinet_inside", primary_reward=True))",
                                          NamesOf(*scene));
  ASSERT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
  Cost place = Cost::Compile(parsed.program(), *scene, d);
  const CarryPlan plan(place, *scene, d);
  ASSERT_TRUE(plan.active());
  ASSERT_TRUE(plan.carry().from_side);
  const int gate = plan.carry().entry_gate_term;
  ASSERT_GE(gate, 0);
  // In front of the cabinet's front (15 cm before the inside site, its handle 8 cm further
  // out) by the apple's radius and 2 cm: never inside the cabinet, at most its bounding box out.
  const double apple_r = 0.032;
  const double before = place.terms()[gate].target;
  EXPECT_GE(before, 0.15 + apple_r + 0.02 - 1e-9);
  EXPECT_LE(before, 0.15 + 0.08 + apple_r + 0.02 + 0.01);
  // The way in is the site's x axis; across it, its y axis (both horizontal).
  const int site = mj_name2id(m, mjOBJ_SITE, "hinge_cabinet_inside");
  const mjtNum* s = d->site_xpos + 3 * site;
  const mjtNum* rot = d->site_xmat + 9 * site;
  const double ux = rot[0], uy = rot[3], nx = rot[1], ny = rot[4];
  mjtNum* q = d->qpos + scene->FindObject("green_apple")->free_qpos_adr;
  auto gate_cost = [&](double along, double across) {
    q[0] = s[0] + along * ux + across * nx;
    q[1] = s[1] + along * uy + across * ny;
    q[2] = s[2];
    mj_kinematics(m, d);
    return place.UnweightedTermCost(d, gate);
  };
  // Lined up: free to go in.
  EXPECT_EQ(gate_cost(-0.10, 0.0), 0);
  EXPECT_EQ(gate_cost(-0.10, 0.015), 0);
  // Off the way by 6 cm at the front: how far it is past the gate.
  EXPECT_NEAR(gate_cost(-0.16, 0.06), Smooth(before - 0.16, 0.01), 1e-9);
  EXPECT_NEAR(gate_cost(-0.16, -0.06), Smooth(before - 0.16, 0.01), 1e-9);
  // Half off (3 cm, the fade from 2 to 4 cm): half of it.
  EXPECT_NEAR(gate_cost(-0.16, 0.03), Smooth(0.5 * (before - 0.16), 0.01), 1e-9);
  // Off the way but out in front of the gate: nothing.
  EXPECT_EQ(gate_cost(-before - 0.05, 0.10), 0);
  // entry_lined_up_m 0 turns the gate off.
  CarryShapingSettings no_gate;
  no_gate.entry_lined_up_m = 0;
  mj_resetData(m, d);
  mj_kinematics(m, d);
  Cost ungated = Cost::Compile(parsed.program(), *scene, d);
  const CarryPlan ungated_plan(ungated, *scene, d, no_gate);
  EXPECT_TRUE(ungated_plan.carry().from_side);
  EXPECT_EQ(ungated_plan.carry().entry_gate_term, -1);
}

TEST(CarryOnSmallCabinet, TheSideApproachIsTiltedAsFarAsLeavesTheWristRoomAtBothEnds) {
  // The inside site is 0.87 m out from the arm's base and 5 cm above the cabinet's floor: held
  // level or nearly so, the palm there puts the wrist joint (joint 6) near the end of its range.
  auto scene = Scene::Load("small_cabinet");
  World world(*scene);
  mjData* d = world.data();
  const mjModel* m = scene->model();
  const SceneObject* cabinet = scene->FindObject("hinge_cabinet");
  ASSERT_NE(cabinet, nullptr);
  d->qpos[cabinet->articulations[0].qpos_adr] = cabinet->articulations[0].open;
  mj_forward(m, d);
  ParseResult parsed = ParseRewardProgram(R"(minimize_l2_distance_reward("palm", "green_apple")
minimize_l2_distance_reward("green_apple", "hinge_cabinet_inside", primary_reward=True))",
                                          NamesOf(*scene));
  ASSERT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
  const CarryShapingSettings defaults;
  Cost place = Cost::Compile(parsed.program(), *scene, d);
  const CarryPlan plan(place, *scene, d);
  ASSERT_TRUE(plan.carry().from_side);
  const double pitch = plan.carry().side_pitch_rad;
  EXPECT_GT(pitch, defaults.side_pitch_rad);
  EXPECT_LE(pitch, defaults.side_pitch_max_rad + 1e-9);
  EXPECT_DOUBLE_EQ(plan.grasp(d).side_pitch_rad, pitch);

  // The least joint room of the postures holding the apple where it stands and at the inside
  // site, each checked here directly: the chosen pitch leaves more than the shallowest.
  const ArmController arm(m, scene->robot());
  const Robot& robot = scene->robot();
  const int site = mj_name2id(m, mjOBJ_SITE, "hinge_cabinet_inside");
  const mjtNum* apple = d->xpos + 3 * scene->FindObject("green_apple")->body_id;
  const mjtNum* inside = d->site_xpos + 3 * site;
  const double yaw = plan.carry().side_yaw_rad;
  auto least_room = [&](double p) {
    double room = 1;
    for (const mjtNum* at : {apple, inside}) {
      const FrameReach r = arm.SidePostureAt(m, d, {at[0], at[1], at[2]}, yaw, p);
      if (!r.reached) return -1.0;
      for (int j = 0; j < kArmDof; ++j) {
        const double range = robot.q_max[j] - robot.q_min[j];
        room = std::min(room, std::min(r.joints[j] - robot.q_min[j], robot.q_max[j] - r.joints[j]) /
                                  range);
      }
    }
    return room;
  };
  EXPECT_GT(least_room(pitch), least_room(defaults.side_pitch_rad) + 0.03);
  // With the range closed the pitch is the fixed one.
  CarryShapingSettings fixed;
  fixed.side_pitch_max_rad = fixed.side_pitch_rad;
  Cost place_fixed = Cost::Compile(parsed.program(), *scene, d);
  const CarryPlan fixed_plan(place_fixed, *scene, d, fixed);
  EXPECT_DOUBLE_EQ(fixed_plan.carry().side_pitch_rad, fixed.side_pitch_rad);
}

TEST(CarryOnBin, ACubeGoingIntoABinEnteredFromAboveClearsItsRimUntilOverTheOpening) {
  // The bin's walls stand 13 cm above the counter, 9 cm above its inside site (where a cube's
  // centre rests on its floor): 7 cm above the site, a cube's bottom would meet the wall.
  auto scene = Scene::Load("bin");
  World world(*scene);
  mjData* d = world.data();
  const mjModel* m = scene->model();
  mj_kinematics(m, d);
  ParseResult parsed = ParseRewardProgram(R"(minimize_l2_distance_reward("palm", "red_cube")
minimize_l2_distance_reward("red_cube", "blue_bin_inside", primary_reward=True))",
                                          NamesOf(*scene));
  ASSERT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
  Cost place = Cost::Compile(parsed.program(), *scene, d);
  const CarryPlan plan(place, *scene, d);
  ASSERT_TRUE(plan.active());
  EXPECT_FALSE(plan.carry().from_side);  // open above: held from above
  const int term = plan.carry().clearance_term;
  ASSERT_GE(term, 0);
  // The rim 9 cm above the site, the cube's half height 3 cm, and 2 cm over the rim.
  EXPECT_NEAR(place.terms()[term].target, 0.09 + 0.03 + 0.02, 1e-6);
  const int site = mj_name2id(m, mjOBJ_SITE, "blue_bin_inside");
  const mjtNum* s = d->site_xpos + 3 * site;
  mjtNum* q = d->qpos + scene->FindObject("red_cube")->free_qpos_adr;
  auto clearance = [&](double dx, double dz) {
    q[0] = s[0] + dx, q[1] = s[1], q[2] = s[2] + dz;
    mj_kinematics(m, d);
    return place.UnweightedTermCost(d, term);
  };
  // Outside the bin, its bottom level with the rim: it pays.
  EXPECT_GT(clearance(0.20, 0.12), 0);
  // Its bottom 2 cm over the rim: free to cross it.
  EXPECT_EQ(clearance(0.20, 0.14), 0);
  // Over the opening's middle: free to come down.
  EXPECT_EQ(clearance(0.0, 0.05), 0);
  // The rule is the larger of the two: a higher clearance_m wins.
  CarryShapingSettings high;
  high.clearance_m = 0.2;
  mj_resetData(m, d);
  mj_kinematics(m, d);
  Cost place_high = Cost::Compile(parsed.program(), *scene, d);
  const CarryPlan high_plan(place_high, *scene, d, high);
  EXPECT_DOUBLE_EQ(place_high.terms()[high_plan.carry().clearance_term].target, 0.2);
  // A negative rim clearance turns the rule off: clearance_m alone.
  CarryShapingSettings no_rim;
  no_rim.rim_clearance_m = -1;
  Cost place_no_rim = Cost::Compile(parsed.program(), *scene, d);
  const CarryPlan no_rim_plan(place_no_rim, *scene, d, no_rim);
  EXPECT_DOUBLE_EQ(place_no_rim.terms()[no_rim_plan.carry().clearance_term].target,
                   no_rim.clearance_m);
}

TEST(CarryOnKitchen, AnObjectCarriedThroughALowFrontOpeningIsHeldFromBehindAlongTheWayIn) {
  // The small cabinet's inside is entered along +x and has 25 cm above it: a hand pointing down
  // would meet its top with the wrist at the opening.
  auto scene = Scene::Load("kitchen");
  World world(*scene);
  mj_kinematics(scene->model(), world.data());
  constexpr char kPutTheAppleInside[] = R"(minimize_l2_distance_reward("palm", "green_apple")
minimize_l2_distance_reward("green_apple", "hinge_cabinet_inside", primary_reward=True))";
  auto compile = [&](const std::string& text) {
    ParseResult parsed = ParseRewardProgram(text, NamesOf(*scene));
    EXPECT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
    return Cost::Compile(parsed.program(), *scene, world.data());
  };
  Cost place = compile(kPutTheAppleInside);
  const CarryPlan plan(place, *scene, world.data());
  ASSERT_TRUE(plan.active());
  EXPECT_TRUE(plan.carry().from_side);
  EXPECT_NEAR(plan.carry().side_yaw_rad, 0.0, 1e-9);  // along world +x
  EXPECT_EQ(plan.carry().reach_term, -1);             // not reached from above
  EXPECT_GE(plan.carry().entry_term, 0);              // still lined up with the opening
  const SceneObject& apple = *scene->FindObject("green_apple");
  const HandMode g = plan.grasp(world.data());
  EXPECT_TRUE(g.has_side_approach);
  // Tilted down by the pitch the carry chose, within the settings' range.
  EXPECT_DOUBLE_EQ(g.side_pitch_rad, plan.carry().side_pitch_rad);
  EXPECT_GE(g.side_pitch_rad, CarryShapingSettings{}.side_pitch_rad - 1e-9);
  EXPECT_LE(g.side_pitch_rad, CarryShapingSettings{}.side_pitch_max_rad + 1e-9);
  EXPECT_EQ(g.frame_site, -1);
  EXPECT_EQ(g.align_body, -1);
  // The open palm waits behind the apple until it is lined up with it: the fingertips, 1.5 cm
  // ahead of the palm, clear its back.
  EXPECT_EQ(g.descend_body, apple.body_id);
  EXPECT_GT(g.descend_height_m, apple.half_extents[0] + 0.015);
  // With no headroom rule (0 m), the same carry is reached from above.
  CarryShapingSettings never;
  never.side_headroom_m = 0;
  Cost above = compile(kPutTheAppleInside);
  const CarryPlan above_plan(above, *scene, world.data(), never);
  EXPECT_FALSE(above_plan.carry().from_side);
  EXPECT_GE(above_plan.carry().reach_term, 0);
}

}  // namespace
}  // namespace replan
