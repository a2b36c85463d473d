// Hidden mechanisms: T3's block stops the doors by physics alone; locks hold a door against the
// same effort until their predicate holds, act only in the World, and survive save and restore.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "replan/bench/task.h"
#include "replan/bench/task_instance.h"
#include "replan/sim/world.h"

namespace replan {
namespace {

const std::string kData = std::string(REPLAN_SOURCE_DIR) + "/tests/bench/data/";
constexpr double kOpeningTorque = 2.0;  // N m on the hinge: opens a free door fully within 1 s
constexpr int kOneSecond = 333;         // physics steps of 3 ms

// Pushes the right door open with a constant hinge torque for `steps`, the arm holding still
// (at `hold`, or where it is now).
double PushRightDoor(World& world, int steps, const Action* hold = nullptr) {
  const Articulation* door = world.scene().FindArticulation("wooden_cabinet_right_door");
  const int dof = world.model()->jnt_dofadr[door->joint_id];
  world.data()->qfrc_applied[dof] = kOpeningTorque;
  world.Step(hold ? *hold : world.controller().CurrentAction(world.data()), steps);
  world.data()->qfrc_applied[dof] = 0;
  return world.data()->qpos[door->qpos_adr];
}

std::array<double, 3> BodyPos(const World& world, const std::string& object) {
  const SceneObject* obj = world.scene().FindObject(object);
  const mjtNum* p = world.data()->qpos + obj->free_qpos_adr;
  return {p[0], p[1], p[2]};
}

TEST(CabinetBlock, RestsStablyThroughBothHandles) {
  Task task = LoadTask("t3");
  World world(*task.scene);
  TaskInstance instance(task, world);
  instance.Reset(0);
  const auto before = BodyPos(world, "red_block");
  world.Step(world.controller().CurrentAction(world.data()), 2 * kOneSecond);
  const auto after = BodyPos(world, "red_block");
  EXPECT_NEAR(after[0], before[0], 0.003);
  EXPECT_NEAR(after[1], before[1], 0.003);
  EXPECT_NEAR(after[2], before[2], 0.003);
  EXPECT_GT(after[2], 0.55);  // still up at the handles, not on the floor
}

// The handle bars stand 5.2 cm in front of the doors and 8 cm from their free edges: with the
// block through both, pushing a door swings both a little until the block jams at ~0.12 rad.
constexpr double kBlockedDoorMax = 0.15;  // rad

TEST(CabinetBlock, StopsTheRightDoorByPhysicsAlone) {
  Task task = LoadTask("t3");
  ASSERT_TRUE(task.locks.empty());
  World world(*task.scene);
  TaskInstance instance(task, world);
  instance.Reset(0);
  const double after_one_second = PushRightDoor(world, kOneSecond);
  EXPECT_LT(after_one_second, kBlockedDoorMax);
  // Jammed, not just slow: a second second of the same effort gains almost nothing.
  EXPECT_LT(PushRightDoor(world, kOneSecond) - after_one_second, 0.02);
}

TEST(CabinetBlock, WithoutTheBlockTheSameEffortOpensTheDoor) {
  Task task = LoadTask("t2");
  World world(*task.scene);
  TaskInstance instance(task, world);
  instance.Reset(0);
  EXPECT_GT(PushRightDoor(world, kOneSecond), 1.0);
}

// The test task locks the right door until the yellow cube lies beside the red block.
class CabinetLock : public ::testing::Test {
 protected:
  void SetUp() override {
    task_ = LoadTask(kData + "locked_cabinet.yaml");
    world_ = std::make_unique<World>(*task_.scene);
    instance_ = std::make_unique<TaskInstance>(task_, *world_);
    instance_->Reset(0);
  }
  // Moves the cube next to the block (the lock's predicate becomes true).
  void CubeBesideBlock() {
    const auto block = BodyPos(*world_, "red_block");
    mjtNum* cube = world_->data()->qpos + task_.scene->FindObject("yellow_cube")->free_qpos_adr;
    cube[0] = block[0] + 0.08;
    cube[1] = block[1];
    mj_forward(world_->model(), world_->data());
  }
  double RightDoor() const {
    return world_->data()
        ->qpos[task_.scene->FindArticulation("wooden_cabinet_right_door")->qpos_adr];
  }
  Task task_;
  std::unique_ptr<World> world_;
  std::unique_ptr<TaskInstance> instance_;
};

TEST_F(CabinetLock, HoldsTheDoorClosedWhileItsPredicateIsFalse) {
  EXPECT_TRUE(instance_->locked("wooden_cabinet_right_door"));
  EXPECT_LT(std::abs(PushRightDoor(*world_, kOneSecond)), 0.01);
  EXPECT_TRUE(instance_->locked("wooden_cabinet_right_door"));
}

TEST_F(CabinetLock, ReleasesTheDoorWhenItsPredicateHolds) {
  PushRightDoor(*world_, kOneSecond / 2);
  CubeBesideBlock();
  EXPECT_GT(PushRightDoor(*world_, kOneSecond), 1.0);
  EXPECT_FALSE(instance_->locked("wooden_cabinet_right_door"));
}

TEST_F(CabinetLock, HoldsByAConstraintForceNotByTeleporting) {
  PushRightDoor(*world_, 50);
  // The joint-limit constraint is active on the hinge and pushes against the effort.
  const Articulation* door = task_.scene->FindArticulation("wooden_cabinet_right_door");
  const int dof = world_->model()->jnt_dofadr[door->joint_id];
  world_->data()->qfrc_applied[dof] = kOpeningTorque;
  world_->Step(world_->controller().CurrentAction(world_->data()));
  EXPECT_LT(world_->data()->qfrc_constraint[dof], -0.5 * kOpeningTorque);
}

TEST_F(CabinetLock, IsInvisibleToThePlannersModel) {
  const Articulation* door = task_.scene->FindArticulation("wooden_cabinet_right_door");
  const int j = door->joint_id;
  EXPECT_LT(world_->model()->jnt_range[2 * j + 1], 0.01);              // clamped in the World
  EXPECT_DOUBLE_EQ(task_.scene->model()->jnt_range[2 * j + 1], 1.75);  // rollouts' model: open
}

TEST_F(CabinetLock, RestoringAStateRestoresTheLock) {
  const PhysicsState locked = world_->SaveState();
  const Action hold = world_->controller().CurrentAction(world_->data());
  auto push_and_record = [&]() {
    PushRightDoor(*world_, 100, &hold);
    return std::vector<mjtNum>(world_->data()->qpos, world_->data()->qpos + world_->model()->nq);
  };
  const std::vector<mjtNum> first = push_and_record();
  CubeBesideBlock();
  EXPECT_GT(PushRightDoor(*world_, kOneSecond), 1.0);  // released and open
  instance_->RestoreState(locked);
  EXPECT_TRUE(instance_->locked("wooden_cabinet_right_door"));
  EXPECT_EQ(push_and_record(), first);  // the same future, bit for bit
}

TEST_F(CabinetLock, ReleasingTheInstanceReleasesTheWorld) {
  const int j = task_.scene->FindArticulation("wooden_cabinet_right_door")->joint_id;
  instance_.reset();
  EXPECT_DOUBLE_EQ(world_->model()->jnt_range[2 * j + 1], 1.75);
  EXPECT_GT(PushRightDoor(*world_, kOneSecond), 1.0);
}

// Drives an articulation towards open with a constant generalised force for `steps`.
double PushOpen(World& world, const std::string& name, double effort, int steps) {
  const Articulation* art = world.scene().FindArticulation(name);
  const int dof = world.model()->jnt_dofadr[art->joint_id];
  world.data()->qfrc_applied[dof] = art->open > art->closed ? effort : -effort;
  world.Step(world.controller().CurrentAction(world.data()), steps);
  world.data()->qfrc_applied[dof] = 0;
  return world.data()->qpos[art->qpos_adr];
}

TEST(LeverCabinet, DoorsStayShutUntilTheLeverIsPulled) {
  Task task = LoadTask("t5");
  World world(*task.scene);
  TaskInstance instance(task, world);
  instance.Reset(1);
  EXPECT_LT(std::abs(PushOpen(world, "wooden_cabinet_right_door", kOpeningTorque, kOneSecond)),
            0.01);
  EXPECT_LT(std::abs(PushOpen(world, "wooden_cabinet_left_door", kOpeningTorque, kOneSecond)),
            0.01);
  PushOpen(world, "red_lever", 3.0, kOneSecond);  // pull the lever; friction keeps it there
  EXPECT_GE(world.data()->qpos[task.scene->FindArticulation("red_lever")->qpos_adr], 0.96);
  EXPECT_GT(PushOpen(world, "wooden_cabinet_right_door", kOpeningTorque, kOneSecond), 1.0);
}

TEST(LeverCabinet, AFingerFitsBehindTheLeversKnob) {
  // An open finger is 1.4 cm thick and stands 4 cm from the hand's centre line: pulling the knob
  // towards the robot needs that much room between the knob and the cabinet's face.
  Task task = LoadTask("t5");
  World world(*task.scene);
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int base = mj_name2id(m, mjOBJ_GEOM, "cabinet_base");
  ASSERT_GE(base, 0);
  const double face_x = d->geom_xpos[3 * base] - m->geom_size[3 * base];
  const int knob_site = mj_name2id(m, mjOBJ_SITE, "red_lever_handle");
  const double knob_x = d->site_xpos[3 * knob_site];
  const double finger_back = knob_x + task.scene->robot().finger_open_m + 0.014;
  EXPECT_LT(finger_back, face_x - 0.005) << "knob at x=" << knob_x << ", face at x=" << face_x;
}

TEST(LongHorizon, SlideDoorOpensOnlyWithTheWeightOnTheSensor) {
  Task task = LoadTask("t8");
  World world(*task.scene);
  TaskInstance instance(task, world);
  instance.Reset(1);
  constexpr double kSlideForce = 20.0;  // N
  EXPECT_LT(std::abs(PushOpen(world, "slide_cabinet", kSlideForce, kOneSecond)), 0.01);
  // Put the weight on the pad by hand.
  const SceneObject* weight = task.scene->FindObject("weight");
  const auto pad =
      task.scene->PointPosition(world.data(), *task.scene->FindPoint("green_sensor_pad_top"));
  mjtNum* q = world.data()->qpos + weight->free_qpos_adr;
  q[0] = pad[0];
  q[1] = pad[1];
  q[2] = pad[2] + weight->half_extents[2] + 0.002;
  mju_zero(
      world.data()->qvel + world.model()->jnt_dofadr[world.model()->body_jntadr[weight->body_id]],
      6);
  mj_forward(world.model(), world.data());
  world.Step(world.controller().CurrentAction(world.data()), 100);  // let it settle on the pad
  EXPECT_GT(PushOpen(world, "slide_cabinet", kSlideForce, kOneSecond), 0.3);
}

}  // namespace
}  // namespace replan
