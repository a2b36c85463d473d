// The World: exact save/restore, the arm's physical limits, divergence and contact reports.
#include "replan/sim/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "replan/common/error.h"
#include "replan/sim/contacts.h"
#include "replan/sim/frames.h"

namespace replan {
namespace {

class CabinetWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = Scene::Load("cabinet").release(); }
  static void TearDownTestSuite() { delete scene_; }
  static Scene* scene_;
};
Scene* CabinetWorld::scene_ = nullptr;

// A target 30 cm to the side and lower: the arm moves fast.
Action FarTarget(const World& world) {
  Action a = world.controller().CurrentAction(world.data());
  a[1] += 0.3;
  a[2] -= 0.2;
  a[4] = 0.0;
  return a;
}

TEST_F(CabinetWorld, CountsTheFingersThatTouchAnObject) {
  World world(*scene_);
  mjData* d = world.data();
  const SceneObject& cube = *scene_->FindObject("yellow_cube");
  const int index = static_cast<int>(&cube - scene_->objects().data());
  const mjtNum* palm = d->site_xpos + 3 * scene_->robot().palm_site;
  const mjtNum* rot = d->site_xmat + 9 * scene_->robot().palm_site;
  const mjtNum finger_axis[3] = {rot[1], rot[4], rot[7]};  // the fingers close along palm y
  // The 6 cm cube between the open fingers (8 cm apart), square to them, then 1.5 cm along
  // the closing axis, into one finger.
  auto put_cube = [&](double offset) {
    mjtNum* q = d->qpos + cube.free_qpos_adr;
    for (int i = 0; i < 3; ++i) q[i] = palm[i] + offset * finger_axis[i];
    const double yaw = std::atan2(finger_axis[1], finger_axis[0]) / 2;
    q[3] = std::cos(yaw), q[4] = 0, q[5] = 0, q[6] = std::sin(yaw);
    mj_forward(world.model(), d);
  };
  put_cube(0);
  EXPECT_EQ(world.FingersTouching(index), 0);
  EXPECT_FALSE(world.Holding(index));
  put_cube(0.015);
  EXPECT_EQ(world.FingersTouching(index), 1);
  EXPECT_FALSE(world.Holding(index));
}

TEST_F(CabinetWorld, RestoringAStateReproducesTheTrajectoryExactly) {
  World world(*scene_);
  const Action target = FarTarget(world);
  world.Step(target, 100);
  PhysicsState saved = world.SaveState();
  world.Step(target, 200);
  std::vector<mjtNum> first(world.data()->qpos, world.data()->qpos + world.model()->nq);

  world.Step(target, 50);  // wander off, then come back
  world.RestoreState(saved);
  world.Step(target, 200);
  std::vector<mjtNum> second(world.data()->qpos, world.data()->qpos + world.model()->nq);
  EXPECT_EQ(first, second);  // bit for bit
}

TEST_F(CabinetWorld, ResetPutsTheArmAtHomeAtRest) {
  World world(*scene_);
  world.Step(FarTarget(world), 100);
  world.Reset();
  const Robot& robot = scene_->robot();
  for (int j = 0; j < kArmDof; ++j) {
    EXPECT_DOUBLE_EQ(world.data()->qpos[robot.qpos_adr[j]], robot.home[j]);
    EXPECT_EQ(world.data()->qvel[robot.dof_adr[j]], 0);
  }
  EXPECT_EQ(world.data()->time, 0);
}

TEST_F(CabinetWorld, HomePoseHoldsStillUnderGravity) {
  World world(*scene_);
  const Action hold = world.controller().CurrentAction(world.data());
  const mjtNum z0 = world.data()->site_xpos[3 * scene_->robot().palm_site + 2];
  world.Step(hold, 500);  // 1.5 s
  mj_kinematics(world.model(), world.data());
  EXPECT_NEAR(world.data()->site_xpos[3 * scene_->robot().palm_site + 2], z0, 0.005);
}

TEST_F(CabinetWorld, ArmStaysWithinItsSpeedAndTorqueLimits) {
  World world(*scene_);
  const Robot& robot = scene_->robot();
  for (int i = 0; i < 4; ++i) {
    Action a = FarTarget(world);
    a[0] += (i % 2 ? 0.2 : -0.1);
    a[3] = (i % 2 ? 1.5 : -1.5);
    for (int s = 0; s < 150; ++s) {
      ASSERT_TRUE(world.Step(a));
      for (int j = 0; j < kArmDof; ++j) {
        EXPECT_LE(std::abs(world.data()->actuator_force[robot.actuator_id[j]]),
                  robot.torque_max[j] + 1e-9);
      }
    }
  }
  EXPECT_GT(world.max_speed_ratio(), 0.3);  // it did move fast
  EXPECT_LE(world.max_speed_ratio(), 1.0);
}

TEST_F(CabinetWorld, PalmReachesAServoTarget) {
  World world(*scene_);
  Action a = world.controller().CurrentAction(world.data());
  a[0] = 0.45, a[1] = 0.1, a[2] = 0.3, a[3] = 0.7;
  world.Step(a, 700);
  mj_kinematics(world.model(), world.data());
  const mjtNum* palm = world.data()->site_xpos + 3 * scene_->robot().palm_site;
  EXPECT_NEAR(palm[0], 0.45, 0.01);
  EXPECT_NEAR(palm[1], 0.1, 0.01);
  EXPECT_NEAR(palm[2], 0.3, 0.01);
  Action now = world.controller().CurrentAction(world.data());
  EXPECT_NEAR(std::remainder(now[3] - 0.7, M_PI), 0.0, 0.05);  // yaw, modulo the half turn
}

TEST_F(CabinetWorld, TheWristTurnsTheLongWayWhenTheShortWayPassesItsLimit) {
  World world(*scene_);
  mjData* d = world.data();
  const Robot& robot = scene_->robot();
  const int wrist = kArmDof - 1;
  // Which way the palm's yaw goes as the wrist turns towards its upper limit.
  const auto yaw_at = [&](double q) {
    d->qpos[robot.qpos_adr[wrist]] = q;
    mj_forward(world.model(), d);
    return world.controller().CurrentAction(d)[3];
  };
  const double near_limit = robot.q_max[wrist] - 0.1;
  const double towards_limit =
      std::remainder(yaw_at(near_limit) - yaw_at(near_limit - 0.1), 2 * M_PI);
  ASSERT_GT(std::abs(towards_limit), 0.05);
  const double start = yaw_at(near_limit);
  Action a = world.controller().CurrentAction(d);
  // A yaw 0.6 rad on: 0.5 rad past the wrist's limit this way, 2.54 rad the other way.
  a[3] = start + std::copysign(0.6, towards_limit);
  world.Step(a, 700);
  mj_kinematics(world.model(), d);
  const double yaw = world.controller().CurrentAction(d)[3];
  EXPECT_NEAR(std::remainder(yaw - a[3], M_PI), 0.0, 0.05);  // there, modulo the half turn
  const double q = d->qpos[robot.qpos_adr[wrist]];
  EXPECT_LT(q, near_limit - 1.5);  // it went the long way (other joints share the turn)
  EXPECT_GT(q, robot.q_min[wrist]);
}

TEST_F(CabinetWorld, AlignedGraspTurnsThePalmSquareToTheBodyWhateverTheActionYaw) {
  World world(*scene_);
  // Turn the cube 0.5 rad about z.
  const SceneObject& cube = *scene_->FindObject("yellow_cube");
  mjtNum* q = world.data()->qpos + cube.free_qpos_adr;
  q[3] = std::cos(0.25), q[4] = 0, q[5] = 0, q[6] = std::sin(0.25);
  mj_forward(world.model(), world.data());
  HandMode grasp;
  grasp.align_body = cube.body_id;
  grasp.yaw_period_rad = M_PI / 2;
  world.controller().SetGrasp(grasp);
  EXPECT_FALSE(world.controller().active(3));  // the planner no longer samples the yaw
  Action a = world.controller().CurrentAction(world.data());
  a[0] = 0.45, a[1] = 0.1, a[2] = 0.3, a[3] = -2.0;  // the action's yaw is ignored
  world.Step(a, 700);
  mj_kinematics(world.model(), world.data());
  const double yaw = world.controller().CurrentAction(world.data())[3];
  EXPECT_NEAR(std::remainder(yaw - 0.5, M_PI / 2), 0.0, 0.05);
  // Saved and restored with the state.
  PhysicsState saved = world.SaveState();
  world.controller().SetGrasp({});
  world.RestoreState(saved);
  EXPECT_EQ(world.controller().grasp(), grasp);
}

TEST_F(CabinetWorld, APreferredYawPicksWhichOfTheBodysFacesThePalmSquaresTo) {
  World world(*scene_);
  const SceneObject& cube = *scene_->FindObject("yellow_cube");
  HandMode grasp;
  grasp.align_body = cube.body_id;  // the cube stands square to the world axes
  grasp.yaw_period_rad = M_PI / 2;
  grasp.has_preferred_yaw = true;
  const double start = world.controller().CurrentAction(world.data())[3];
  grasp.preferred_yaw_rad = start + M_PI / 2;  // a quarter turn from where the palm is now
  world.controller().SetGrasp(grasp);
  Action a = world.controller().CurrentAction(world.data());
  a[0] = 0.45, a[1] = 0.1, a[2] = 0.3;
  world.Step(a, 700);
  mj_kinematics(world.model(), world.data());
  const double yaw = world.controller().CurrentAction(world.data())[3];
  // Square to the cube, and the face nearest the preference (modulo the hand's half turn).
  EXPECT_NEAR(std::remainder(yaw, M_PI / 2), 0.0, 0.05);
  const double nearest = M_PI / 2 * std::round(grasp.preferred_yaw_rad / (M_PI / 2));
  EXPECT_NEAR(std::remainder(yaw - nearest, M_PI), 0.0, 0.05);
}

// The open hand's floor 6 cm above the cube's centre while the palm is off it by more than
// these (m) along the fingers' width and their closing axis.
HandMode FloorOver(const SceneObject& cube, double within_x, double within_y) {
  HandMode grasp;
  grasp.descend_body = cube.body_id;
  grasp.descend_height_m = 0.06;
  grasp.descend_within_x_m = within_x;
  grasp.descend_within_y_m = within_y;
  return grasp;
}

TEST_F(CabinetWorld, AnOpenHandComesDownOnABoxOnlyOverIt) {
  World world(*scene_);
  const SceneObject& cube = *scene_->FindObject("yellow_cube");
  world.controller().SetGrasp(FloorOver(cube, 0.02, 0.007));
  const mjtNum* c = world.data()->xpos + 3 * cube.body_id;
  const mjtNum* palm = world.data()->site_xpos + 3 * scene_->robot().palm_site;
  const mjtNum* rot = world.data()->site_xmat + 9 * scene_->robot().palm_site;
  // Sent beside the cube, 3 cm off along the fingers' closing axis (the palm's y) and level
  // with its middle, where an open finger would stand on the cube: the palm stays up.
  Action a = world.controller().CurrentAction(world.data());
  a[0] = c[0] + 0.03 * rot[1], a[1] = c[1] + 0.03 * rot[4], a[2] = c[2];
  double lowest = palm[2];
  for (int i = 0; i < 700; ++i) {
    world.Step(a);
    lowest = std::min(lowest, palm[2]);
  }
  EXPECT_GT(lowest, c[2] + 0.06 - 0.005);
  // Sent to the cube's middle: it comes down over it.
  a[0] = c[0], a[1] = c[1];
  world.Step(a, 700);
  EXPECT_LT(palm[2], c[2] + 0.02);
  EXPECT_LT(std::hypot(palm[0] - c[0], palm[1] - c[1]), 0.007);
}

TEST_F(CabinetWorld, AnOpenHandComesDownOnABoxOnlySquareToIt) {
  World world(*scene_);
  const SceneObject& cube = *scene_->FindObject("yellow_cube");
  HandMode grasp = FloorOver(cube, 0.012, 0.004);
  grasp.descend_half_m = {cube.half_extents[0], cube.half_extents[1]};
  world.controller().SetGrasp(grasp);
  const mjtNum* c = world.data()->xpos + 3 * cube.body_id;
  const mjtNum* palm = world.data()->site_xpos + 3 * scene_->robot().palm_site;
  const double square = FloorYaw(world.data()->xmat + 9 * cube.body_id);
  // Right over its middle but turned 0.3 rad from its faces, where a corner reaches past the
  // open finger's pad: the palm stays up.
  Action a = world.controller().CurrentAction(world.data());
  a[0] = c[0], a[1] = c[1], a[2] = c[2], a[3] = square + 0.3;
  double lowest = palm[2];
  for (int i = 0; i < 700; ++i) {
    world.Step(a);
    lowest = std::min(lowest, palm[2]);
  }
  EXPECT_GT(lowest, c[2] + 0.06 - 0.005);
  // Square to it (a quarter turn off is square too): it comes down.
  a[3] = square + M_PI / 2;
  world.Step(a, 700);
  EXPECT_LT(palm[2], c[2] + 0.02);
}

TEST_F(CabinetWorld, AnOpenHandAlreadyDownBesideABoxIsNotLiftedByItsFloor) {
  World world(*scene_);
  const SceneObject& cube = *scene_->FindObject("yellow_cube");
  const mjtNum* c = world.data()->xpos + 3 * cube.body_id;
  const mjtNum* palm = world.data()->site_xpos + 3 * scene_->robot().palm_site;
  const mjtNum* rot = world.data()->site_xmat + 9 * scene_->robot().palm_site;
  // Down beside the cube, 8 cm off along the fingers' closing axis, fingertips below its top.
  Action a = world.controller().CurrentAction(world.data());
  a[0] = c[0] + 0.08 * rot[1], a[1] = c[1] + 0.08 * rot[4], a[2] = c[2] + 0.035;
  world.Step(a, 700);
  ASSERT_LT(palm[2], c[2] + 0.04);
  HandMode grasp = FloorOver(cube, 0.012, 0.004);
  // Held only while the palm is above the fingertips' height at the cube's top: it stays down.
  grasp.descend_above_m = cube.half_extents[2] + 0.015;
  world.controller().SetGrasp(grasp);
  world.Step(a, 300);
  EXPECT_LT(palm[2], c[2] + 0.04);
  // Without that bound the floor lifts it.
  grasp.descend_above_m = std::numeric_limits<double>::lowest();
  world.controller().SetGrasp(grasp);
  world.Step(a, 300);
  EXPECT_GT(palm[2], c[2] + 0.055);
}

TEST_F(CabinetWorld, AnOpenHandTurningToAFrameFromTheSideWaitsBehindIt) {
  World world(*scene_);
  const mjModel* m = world.model();
  mjData* d = world.data();
  // The red block through the cabinet's handles, as T3 puts it; its right end is approached
  // along world +x, the fingers closing vertically.
  const int free = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "red_block_free")];
  const double pose[7] = {0.574, 0, 0.608, 1, 0, 0, 0};
  mju_copy(d->qpos + free, pose, 7);
  const int site = mj_name2id(m, mjOBJ_SITE, "red_block_right_side");
  ASSERT_GE(site, 0);
  HandMode grasp;
  grasp.frame_site = site;
  grasp.frame_standoff_m = 0.06;
  world.controller().SetGrasp(grasp);
  mj_kinematics(m, d);
  const mjtNum* s = d->site_xpos + 3 * site;
  const mjtNum* palm = d->site_xpos + 3 * scene_->robot().palm_site;
  const mjtNum* rot = d->site_xmat + 9 * scene_->robot().palm_site;
  const mjtNum* frame = d->site_xmat + 9 * site;
  Action a = world.controller().CurrentAction(d);
  a[0] = s[0], a[1] = s[1], a[2] = s[2];
  // How far the hand is turned from the frame, either way round its approach axis.
  auto turned = [&] {
    double same = 0, flipped = 0;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double dot = rot[3 * i + k] * frame[3 * i + k];
        same += dot;
        flipped += k == 2 ? dot : -dot;
      }
    }
    return std::acos(std::clamp((std::max(same, flipped) - 1) / 2, -1.0, 1.0));
  };
  const double start_turn = turned();
  ASSERT_GT(start_turn, 0.5);        // from home the hand points down, the frame sideways
  double nearest_while_turned = -1;  // the palm's most forward point along the approach axis
  bool seen = false;
  for (int i = 0; i < 1500; ++i) {
    world.Step(a);
    if (turned() > 0.4) {
      const double along =
          (palm[0] - s[0]) * frame[2] + (palm[1] - s[1]) * frame[5] + (palm[2] - s[2]) * frame[8];
      nearest_while_turned = seen ? std::max(nearest_while_turned, along) : along;
      seen = true;
    }
  }
  ASSERT_TRUE(seen);
  EXPECT_LT(nearest_while_turned, -0.05);
  // Turned to it, the palm goes on to the site.
  EXPECT_LT(turned(), 0.2);
  EXPECT_LT(mju_dist3(palm, s), 0.02);
}

TEST_F(CabinetWorld, ThePostureAtAPalmPoseHasThePalmThere) {
  World world(*scene_);
  const Robot& robot = scene_->robot();
  const std::array<double, 3> at = {0.35, -0.15, 0.6};
  const std::vector<double> q = world.controller().PostureAt(world.model(), at, 0.4);
  ASSERT_EQ(q.size(), static_cast<size_t>(kArmDof));
  mjData* d = world.data();
  for (int j = 0; j < kArmDof; ++j) {
    d->qpos[robot.qpos_adr[j]] = q[j];
    EXPECT_GT(q[j], robot.q_min[j]);
    EXPECT_LT(q[j], robot.q_max[j]);
  }
  mj_kinematics(world.model(), d);
  const mjtNum* palm = d->site_xpos + 3 * robot.palm_site;
  const mjtNum* mat = d->site_xmat + 9 * robot.palm_site;
  EXPECT_LT(mju_dist3(palm, at.data()), 0.005);
  EXPECT_LT(mat[8], -0.99);  // pointing down
  EXPECT_NEAR(std::remainder(FloorYaw(mat) - 0.4, M_PI), 0.0, 0.05);
  // Out of the arm's reach: no posture.
  EXPECT_TRUE(world.controller().PostureAt(world.model(), {1.6, 0, 0.5}, 0).empty());
}

TEST_F(CabinetWorld, AJointTargetMovesTheJointsToItWhateverTheAction) {
  World world(*scene_);
  const Robot& robot = scene_->robot();
  HandMode grasp;
  grasp.joint_target = world.controller().PostureAt(world.model(), {0.3, 0.2, 0.7}, -0.3);
  ASSERT_FALSE(grasp.joint_target.empty());
  world.controller().SetGrasp(grasp);
  Action a = world.controller().CurrentAction(world.data());  // holds the palm where it is
  world.Step(a, 600);
  for (int j = 0; j < kArmDof; ++j) {
    EXPECT_NEAR(world.data()->qpos[robot.qpos_adr[j]], grasp.joint_target[j], 0.02) << j;
  }
  EXPECT_LE(world.max_speed_ratio(), 1.0);
  // A target for another arm is refused.
  grasp.joint_target.pop_back();
  EXPECT_THROW(world.controller().SetGrasp(grasp), InputError);
}

TEST_F(CabinetWorld, AFixedGripperOpeningOverridesTheActions) {
  World world(*scene_);
  const int finger = scene_->robot().finger_qpos_adr[0];
  const double open = scene_->robot().finger_open_m;
  Action a = world.controller().CurrentAction(world.data());
  a[4] = 0;  // the action asks for closed fingers
  HandMode grasp;
  grasp.gripper = 1;
  world.controller().SetGrasp(grasp);
  EXPECT_FALSE(world.controller().active(4));  // the planner no longer samples the gripper
  world.Step(a, 300);
  EXPECT_GT(world.data()->qpos[finger], 0.9 * open);
  grasp.gripper = 0;
  world.controller().SetGrasp(grasp);
  a[4] = 1;  // now the action asks for open fingers
  world.Step(a, 300);
  EXPECT_LT(world.data()->qpos[finger], 0.1 * open);
  world.controller().SetGrasp({});
  EXPECT_TRUE(world.controller().active(4));
  world.Step(a, 300);
  EXPECT_GT(world.data()->qpos[finger], 0.9 * open);
}

// The total normal force the finger pads press on a body with.
double FingerSqueeze(const World& world, int body) {
  double total = 0;
  for (const BodyContact& c : ContactsOf(world.model(), world.data(), body)) {
    const int other = world.model()->geom_bodyid[c.other_geom];
    if (world.scene().robot().OwnsBody(other)) total += c.normal_force;
  }
  return total;
}

// Puts a free body's origin at `pos` with its x axis along the palm's x (so its y axis is the
// fingers' closing axis), at rest.
void PutUnderPalm(World& world, const SceneObject& o, const mjtNum* pos) {
  mjData* d = world.data();
  const mjtNum* rot = d->site_xmat + 9 * world.scene().robot().palm_site;
  const double yaw = std::atan2(rot[3], rot[0]) / 2;  // the palm's x axis, halved for the quat
  mjtNum* q = d->qpos + o.free_qpos_adr;
  for (int i = 0; i < 3; ++i) q[i] = pos[i];
  q[3] = std::cos(yaw), q[4] = 0, q[5] = 0, q[6] = std::sin(yaw);
  mju_zero(d->qvel + world.model()->jnt_dofadr[world.model()->body_jntadr[o.body_id]], 6);
  mj_forward(world.model(), d);
}

TEST_F(CabinetWorld, AnObjectAtRestIsPushedUpByItsContactsWithItsOwnWeight) {
  World world(*scene_);
  world.Step(world.controller().CurrentAction(world.data()), 100);
  const SceneObject& cube = *scene_->FindObject("yellow_cube");
  const std::vector<BodyContact> contacts = ContactsOf(world.model(), world.data(), cube.body_id);
  ASSERT_FALSE(contacts.empty());
  double up = 0;
  for (const BodyContact& c : contacts) {
    EXPECT_NE(world.model()->geom_bodyid[c.other_geom], cube.body_id);
    EXPECT_GT(c.normal_z, 0.99);  // it stands on a flat top: every normal points up into it
    up += c.normal_force * c.normal_z;
  }
  const double weight = world.model()->body_subtreemass[cube.body_id] * 9.81;
  EXPECT_NEAR(up, weight, 0.05 * weight);
}

TEST_F(CabinetWorld, AShutHandSqueezesAtTheGrippersForceLimitWithoutSinkingIn) {
  World world(*scene_);
  const SceneObject& cube = *scene_->FindObject("yellow_cube");
  const int index = static_cast<int>(&cube - scene_->objects().data());
  const mjtNum* palm = world.data()->site_xpos + 3 * scene_->robot().palm_site;
  const mjtNum at_palm[3] = {palm[0], palm[1], palm[2]};
  PutUnderPalm(world, cube, at_palm);
  HandMode shut;
  shut.gripper = 0;
  world.controller().SetGrasp(shut);
  world.Step(world.controller().CurrentAction(world.data()), 200);
  ASSERT_TRUE(world.Holding(index));
  // A real Panda hand grasps with up to 70 N per finger; a servo shut on its closed position
  // would press with kp times the shortfall instead (33 N in all on a 2.2 cm bar).
  EXPECT_GT(FingerSqueeze(world, cube.body_id), 120);
  EXPECT_LT(FingerSqueeze(world, cube.body_id), 160);
  // The pads' contacts are stiff: at that force they sink under 2 mm into the 6 cm cube.
  const Robot& robot = scene_->robot();
  const double gap =
      world.data()->qpos[robot.finger_qpos_adr[0]] + world.data()->qpos[robot.finger_qpos_adr[1]];
  EXPECT_GT(gap, 2 * cube.half_extents[1] - 0.002);
}

// Raises the hand clear of the counter and hangs the kettle from it by its bar, the fingers shut
// under `grasp`. Returns the action that holds the hand there.
Action HangTheKettleAtTheHand(World& world, HandMode grasp) {
  const Scene& scene = world.scene();
  Action up = world.controller().CurrentAction(world.data());
  up[2] += 0.15;
  world.Step(up, 300);
  const SceneObject& kettle = *scene.FindObject("blue_kettle");
  const int handle = mj_name2id(world.model(), mjOBJ_SITE, "blue_kettle_handle");
  if (handle < 0) {
    ADD_FAILURE() << "kitchen: no site blue_kettle_handle";
    return up;
  }
  const mjtNum* palm = world.data()->site_xpos + 3 * scene.robot().palm_site;
  const mjtNum* site = world.data()->site_xpos + 3 * handle;
  PutUnderPalm(world, kettle, palm);
  const mjtNum below[3] = {2 * palm[0] - site[0], 2 * palm[1] - site[1], 2 * palm[2] - site[2]};
  PutUnderPalm(world, kettle, below);  // now the handle is at the palm
  grasp.gripper = 0;
  world.controller().SetGrasp(grasp);
  world.Step(up, 200);
  EXPECT_TRUE(world.Holding(static_cast<int>(&kettle - scene.objects().data())));
  return up;
}

TEST(KitchenWorld, AKettleHeldByItsHandleDoesNotTurnInTheHand) {
  std::unique_ptr<Scene> scene = Scene::Load("kitchen");
  World world(*scene);
  const Action up = HangTheKettleAtTheHand(world, {});
  const SceneObject& kettle = *scene->FindObject("blue_kettle");
  // 0.7 N m about the bar (the palm's x axis): what dragging the 0.7 kg kettle's base along
  // the counter asks, 19 cm below the bar.
  const mjtNum* rot = world.data()->site_xmat + 9 * scene->robot().palm_site;
  for (int i = 0; i < 3; ++i)
    world.data()->xfrc_applied[6 * kettle.body_id + 3 + i] = 0.7 * rot[3 * i];
  world.Step(up, 300);
  const mjtNum* k = world.data()->xmat + 9 * kettle.body_id;
  EXPECT_LT(std::acos(std::clamp(k[8], -1.0, 1.0)), 0.1);  // its axis stays within 6 degrees
}

TEST(KitchenWorld, AFixedYawHoldsAgainstAHeldBodysTwist) {
  // A hand that squares itself to a body's faces turns with that body once it holds it: a held
  // object slipping in the fingers would turn the hand further, and so on. Holding, the hand
  // keeps a fixed yaw instead.
  std::unique_ptr<Scene> scene = Scene::Load("kitchen");
  World world(*scene);
  const SceneObject& kettle = *scene->FindObject("blue_kettle");
  HandMode grasp;
  grasp.has_fixed_yaw = true;
  grasp.fixed_yaw_rad = world.controller().CurrentAction(world.data())[3];
  grasp.align_body = kettle.body_id;  // overridden by the fixed yaw
  grasp.yaw_period_rad = M_PI;
  const Action up = HangTheKettleAtTheHand(world, grasp);
  EXPECT_NEAR(world.controller().TopDownYaw(world.data(), 0), grasp.fixed_yaw_rad, 1e-12);
  mj_kinematics(world.model(), world.data());
  const double start = world.controller().CurrentAction(world.data())[3];
  // Half a newton metre about the vertical for 1.8 s, as a slipping, swinging load might.
  world.data()->xfrc_applied[6 * kettle.body_id + 5] = 0.5;
  world.Step(up, 900);
  mj_kinematics(world.model(), world.data());
  const double yaw = world.controller().CurrentAction(world.data())[3];
  EXPECT_LT(std::abs(std::remainder(yaw - start, 2 * M_PI)), 0.05);
}

TEST(KitchenWorld, AHandHeldFromTheSideComesInAlongItsApproachOnlyLinedUp) {
  std::unique_ptr<Scene> scene = Scene::Load("kitchen");
  World world(*scene);
  const SceneObject& apple = *scene->FindObject("green_apple");
  HandMode grasp;
  grasp.has_side_approach = true;
  grasp.side_yaw_rad = 0;  // along +x, tilted 0.35 rad down
  grasp.side_pitch_rad = 0.35;
  grasp.descend_body = apple.body_id;
  grasp.descend_height_m = 0.07;  // behind the apple's centre along the approach
  grasp.descend_within_x_m = 0.012;
  grasp.descend_within_y_m = 0.004;
  world.controller().SetGrasp(grasp);
  EXPECT_FALSE(world.controller().active(3));  // the yaw is the approach's
  mjData* d = world.data();
  const mjtNum* c = d->xpos + 3 * apple.body_id;
  const mjtNum* palm = d->site_xpos + 3 * scene->robot().palm_site;
  const mjtNum* rot = d->site_xmat + 9 * scene->robot().palm_site;
  const mjtNum approach[3] = {std::cos(0.35), 0, -std::sin(0.35)};
  auto behind = [&] {
    return (c[0] - palm[0]) * approach[0] + (c[1] - palm[1]) * approach[1] +
           (c[2] - palm[2]) * approach[2];
  };
  // Sent to 3 cm beside the apple's centre across the approach (along world y, the fingers'
  // closing axis), where an open finger would run into it: the palm stays 7 cm behind it.
  Action a = world.controller().CurrentAction(d);
  a[0] = c[0], a[1] = c[1] + 0.03, a[2] = c[2];
  double nearest = behind();
  for (int i = 0; i < 700; ++i) {
    world.Step(a);
    nearest = std::min(nearest, behind());
  }
  EXPECT_GT(nearest, 0.07 - 0.005);
  // Pointing along the approach, the fingers closing horizontally.
  mj_kinematics(world.model(), d);
  const double along = rot[2] * approach[0] + rot[5] * approach[1] + rot[8] * approach[2];
  EXPECT_GT(along, std::cos(0.05));
  EXPECT_LT(std::abs(rot[7]), 0.05);  // the palm's y axis (the closing axis) has no vertical part
  // Sent to its centre, lined up: the palm comes in to it.
  a[1] = c[1];
  world.Step(a, 700);
  EXPECT_LT(mju_dist3(palm, c), 0.015);
}

TEST_F(CabinetWorld, HooksRunAfterEveryStep) {
  World world(*scene_);
  int calls = 0;
  world.AddStepHook([&](World&) { ++calls; });
  world.Step(world.controller().CurrentAction(world.data()), 7);
  EXPECT_EQ(calls, 7);
}

TEST_F(CabinetWorld, ABlowUpEndsWithDivergenceNotACrash) {
  World world(*scene_);
  world.data()->qvel[scene_->robot().dof_adr[0]] = 1e9;
  Action hold = world.controller().CurrentAction(world.data());
  bool ok = world.Step(hold, 10);
  EXPECT_FALSE(ok);
  EXPECT_TRUE(world.diverged());
  EXPECT_FALSE(world.divergence().empty());
  EXPECT_FALSE(world.Step(hold));  // stays stopped
}

TEST_F(CabinetWorld, ReportsTheObjectsTheRobotTouched) {
  World world(*scene_);
  // Press the palm down onto the yellow cube.
  const SceneObject* cube = scene_->FindObject("yellow_cube");
  const mjtNum* c = world.data()->xpos + 3 * cube->body_id;
  Action a = {c[0], c[1], c[2] + 0.02, 0, 0};
  world.Step(a, 600);
  auto touched = world.TouchedObjects();
  EXPECT_NE(std::find(touched.begin(), touched.end(), "yellow_cube"), touched.end());
  EXPECT_EQ(std::find(touched.begin(), touched.end(), "wooden_cabinet"), touched.end());
}

}  // namespace
}  // namespace replan
