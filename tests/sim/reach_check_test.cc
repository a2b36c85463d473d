#include "replan/sim/reach_check.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <string>

#include "replan/sim/arm_controller.h"
#include "replan/sim/scene.h"

namespace replan {
namespace {

const HandleReach* Find(const std::vector<HandleReach>& all, const std::string& part) {
  for (const auto& r : all) {
    if (r.part == part) return &r;
  }
  return nullptr;
}

TEST(HandleReach, TheWoodenCabinetsDoorsCanBeHeldByTheirHandlesAllTheWayOpen) {
  const auto scene = Scene::Load("cabinet");
  const ArmController arm(scene->model(), scene->robot());
  const auto all = CheckHandleReach(*scene, arm, 6);
  ASSERT_EQ(all.size(), 2u);  // one handle per door, each moved by its own door only
  for (const auto& r : all) {
    EXPECT_TRUE(r.held_throughout()) << r.part;
    ASSERT_EQ(r.samples.size(), 6u);
    EXPECT_DOUBLE_EQ(r.samples.front().joint_value, r.closed);
    EXPECT_DOUBLE_EQ(r.samples.back().joint_value, r.open);
    EXPECT_EQ(r.samples.back().reach.joints.size(), static_cast<size_t>(kArmDof));
  }
  EXPECT_EQ(Find(all, "wooden_cabinet_right_handle")->articulation, "wooden_cabinet_right_door");
  EXPECT_EQ(Find(all, "wooden_cabinet_left_handle")->articulation, "wooden_cabinet_left_door");
}

TEST(HandleReach, ADoorHingedOnTheSideAwayFromTheArmTurnsItsHandleOutOfReachPartWayOpen) {
  // The kitchen's small cabinet stands off to the arm's right, hinged on its far edge: as the
  // door opens its handle swings out and turns away, and past about 1 rad no posture holds it.
  // The microwave, hinged on the edge nearer the arm, is held all the way.
  const auto scene = Scene::Load("kitchen");
  const ArmController arm(scene->model(), scene->robot());
  const auto all = CheckHandleReach(*scene, arm, 11);
  const HandleReach* cabinet = Find(all, "hinge_cabinet_handle");
  const HandleReach* microwave = Find(all, "microwave_handle");
  ASSERT_NE(cabinet, nullptr);
  ASSERT_NE(microwave, nullptr);
  EXPECT_TRUE(microwave->held_throughout());
  EXPECT_FALSE(cabinet->held_throughout());
  EXPECT_GE(cabinet->held_to_fraction, 0.3);
  EXPECT_LE(cabinet->held_to_fraction, 0.8);
  // Where it is not held, the palm ends short of the handle, not merely turned.
  const auto& open = cabinet->samples.back().reach;
  EXPECT_FALSE(open.reached);
  EXPECT_TRUE(open.joints.empty());
  EXPECT_GT(open.position_error_m, 0.01);
}

TEST(HandleReach, ThePostureFoundPutsThePalmOnTheHandleInItsFrameAndLeavesTheStateAlone) {
  const auto scene = Scene::Load("cabinet");
  const mjModel* m = scene->model();
  const Robot& robot = scene->robot();
  const ArmController arm(m, robot);
  const Articulation* door = scene->FindArticulation("wooden_cabinet_right_door");
  ASSERT_NE(door, nullptr);
  const SceneObject* cabinet = scene->FindObject("wooden_cabinet");
  const auto part = std::find_if(cabinet->parts.begin(), cabinet->parts.end(),
                                 [](const Part& p) { return p.name == "wooden_cabinet_right_handle"; });
  ASSERT_NE(part, cabinet->parts.end());
  mjData* d = mj_makeData(m);
  d->qpos[door->qpos_adr] = 0.8;
  const std::vector<double> before(d->qpos, d->qpos + m->nq);
  const FrameReach reach = arm.FramePostureAt(m, d, part->site_id);
  EXPECT_EQ(std::vector<double>(d->qpos, d->qpos + m->nq), before);
  ASSERT_TRUE(reach.reached);
  ASSERT_EQ(reach.joints.size(), static_cast<size_t>(kArmDof));
  for (int j = 0; j < kArmDof; ++j) d->qpos[robot.qpos_adr[j]] = reach.joints[j];
  mj_kinematics(m, d);
  const mjtNum* palm = d->site_xmat + 9 * robot.palm_site;
  const mjtNum* site = d->site_xmat + 9 * part->site_id;
  EXPECT_LT(mju_dist3(d->site_xpos + 3 * robot.palm_site, d->site_xpos + 3 * part->site_id), 0.005);
  // Same approach axis (the matrices' third columns), fingers across the bar either way round.
  EXPECT_GT(palm[2] * site[2] + palm[5] * site[5] + palm[8] * site[8], 0.998);
  EXPECT_GT(std::abs(palm[0] * site[0] + palm[3] * site[3] + palm[6] * site[6]), 0.998);
  mj_deleteData(d);
}

const EntryReach* FindEntry(const std::vector<EntryReach>& all, const std::string& part) {
  for (const auto& e : all) {
    if (e.part == part) return &e;
  }
  return nullptr;
}

// The carry's defaults: held from the side under less than 0.3 m of room, tilted down 0.35 rad.
constexpr double kHeadroom = 0.3, kPitch = 0.35;
const std::vector<double> kPitches = {kPitch};

TEST(EntryReach, ALowCabinetsInsideIsReachedFromTheSideAlongItsWayIn) {
  const auto scene = Scene::Load("small_cabinet");
  const ArmController arm(scene->model(), scene->robot());
  const auto all = CheckEntryReach(*scene, arm, kHeadroom, kPitches);
  const EntryReach* inside = FindEntry(all, "hinge_cabinet_inside");
  ASSERT_NE(inside, nullptr);
  EXPECT_TRUE(inside->from_side);
  // The cabinet is turned -0.45 rad about z and entered along its x axis.
  EXPECT_NEAR(inside->yaw_rad, -0.45, 1e-6);
  EXPECT_TRUE(inside->reach.reached);
  EXPECT_EQ(inside->reach.joints.size(), static_cast<size_t>(kArmDof));
  // Without the low top the same way in is taken from above.
  const auto no_headroom_rule = CheckEntryReach(*scene, arm, 0.0, kPitches);
  EXPECT_FALSE(FindEntry(no_headroom_rule, "hinge_cabinet_inside")->from_side);
}

TEST(EntryReach, ATallCabinetsInsideIsReachedFromAbove) {
  const auto scene = Scene::Load("cabinet");
  const ArmController arm(scene->model(), scene->robot());
  const auto all = CheckEntryReach(*scene, arm, kHeadroom, kPitches);
  const EntryReach* inside = FindEntry(all, "wooden_cabinet_inside");
  ASSERT_NE(inside, nullptr);
  EXPECT_FALSE(inside->from_side);
  EXPECT_TRUE(inside->reach.reached);
}

TEST(EntryReach, APointBeyondTheArmsReachIsNotReachedFromTheSide) {
  const auto scene = Scene::Load("cabinet");
  const ArmController arm(scene->model(), scene->robot());
  const mjModel* m = scene->model();
  mjData* d = mj_makeData(m);
  const FrameReach far = arm.SidePostureAt(m, d, {1.4, 0, 0.5}, 0, kPitch);
  EXPECT_FALSE(far.reached);
  EXPECT_TRUE(far.joints.empty());
  EXPECT_GT(far.position_error_m, 0.2);
  const FrameReach near = arm.SidePostureAt(m, d, {0.5, 0, 0.5}, 0, kPitch);
  EXPECT_TRUE(near.reached);
  mj_deleteData(d);
}

TEST(ScenePackages, TheShippedScenesAreListedByName) {
  const auto names = Scene::PackageNames();
  for (const char* name : {"cabinet", "kitchen", "lever_cabinet", "long_horizon"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  // The robot's folder holds no catalogue: not a scene.
  EXPECT_EQ(std::find(names.begin(), names.end(), "robot"), names.end());
}

}  // namespace
}  // namespace replan
