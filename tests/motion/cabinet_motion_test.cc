// The MPC and motion controller on the cabinet scene in real physics, over seeds. Each seed
// moves the arm's start joints by up to 0.05 rad and the cube by up to 2 cm, and seeds the MPC.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "replan/control/motion_controller.h"
#include "replan/sim/frames.h"
#include "replan/sim/world.h"

namespace replan {
namespace {

class CabinetMotion : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = Scene::Load("cabinet").release(); }
  static void TearDownTestSuite() { delete scene_; }

  // A World perturbed by `seed`.
  std::unique_ptr<World> MakeWorld(int seed) {
    auto world = std::make_unique<World>(*scene_);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> joint(-0.05, 0.05), shift(-0.02, 0.02);
    mjData* d = world->data();
    for (int j = 0; j < kArmDof; ++j) d->qpos[scene_->robot().qpos_adr[j]] += joint(rng);
    const SceneObject* cube = scene_->FindObject("yellow_cube");
    d->qpos[cube->free_qpos_adr] += shift(rng);
    d->qpos[cube->free_qpos_adr + 1] += shift(rng);
    mj_forward(world->model(), d);
    return world;
  }

  MotionResult Run(World& world, const std::string& program, int seed, MotionSettings settings = {}) {
    settings.sampling.seed = seed;
    MotionController controller(world, settings);
    return controller.Run(program);
  }

  static Scene* scene_;
};
Scene* CabinetMotion::scene_ = nullptr;

constexpr char kOpenRightDoor[] = R"(reset_reward()
minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle")
set_joint_fraction_reward("wooden_cabinet", 1, primary_reward=True)
execute_plan())";

TEST_F(CabinetMotion, OpensTheRightDoorAndLetsGoOfItForAtLeastNineOfTenSeeds) {
  int successes = 0;
  for (int seed = 0; seed < 10; ++seed) {
    auto world = MakeWorld(seed);
    MotionResult r = Run(*world, kOpenRightDoor, seed);
    const Articulation* door = scene_->FindArticulation("wooden_cabinet");
    const double angle = world->data()->qpos[door->qpos_adr];
    // The hand let go of the handle and reached the retract pose.
    const mjtNum* palm = world->data()->site_xpos + 3 * scene_->robot().palm_site;
    const double from_pose = mju_dist3(palm, MotionSettings{}.retract.position.data());
    const bool open = r.success && angle >= 1.4 && from_pose < 0.05;
    successes += open;
    // ... ready for the next step: the hand at its home yaw (the gripper is symmetric under a
    // half turn) and every joint clear of its limits.
    if (open) {
      const Robot& robot = scene_->robot();
      const mjtNum* mat = world->data()->site_xmat + 9 * robot.palm_site;
      const double turn = std::remainder(FloorYaw(mat) - robot.home_palm_yaw_rad, M_PI);
      EXPECT_LT(std::abs(turn), 0.15) << "seed " << seed;
      for (int j = 0; j < kArmDof; ++j) {
        const double q = world->data()->qpos[robot.qpos_adr[j]];
        const double fraction = (q - robot.q_min[j]) / (robot.q_max[j] - robot.q_min[j]);
        EXPECT_GT(fraction, 0.05) << "seed " << seed << " joint" << j + 1;
        EXPECT_LT(fraction, 0.95) << "seed " << seed << " joint" << j + 1;
      }
    }
    // The door moved by contact with the robot, not by itself, and it stays open after retract.
    if (open) {
      EXPECT_NE(std::find(r.touched.begin(), r.touched.end(), "wooden_cabinet"), r.touched.end());
    }
    // The result says whether the door was still open once the arm withdrew.
    if (r.success) {
      EXPECT_TRUE(r.retracted);
      auto primary = std::find_if(r.terms.begin(), r.terms.end(),
                                  [](const TermReport& t) { return t.primary; });
      ASSERT_NE(primary, r.terms.end());
      EXPECT_EQ(r.held_after_retract, primary->after_retract_cost <= MotionSettings{}.success_cost)
          << "seed " << seed;
      if (r.held_after_retract) {
        EXPECT_GE(angle, 1.4) << "seed " << seed;
      }
    }
    EXPECT_LE(r.max_speed_ratio, 1.0) << "seed " << seed;
    std::printf(
        "seed %d: %s, %d steps, door %.2f rad, palm %.3f m from the retract pose, %.1f s wall\n",
        seed, MotionReasonName(r.reason), r.control_steps, angle, from_pose, r.wall_time_s);
  }
  EXPECT_GE(successes, 9);
}

TEST_F(CabinetMotion, PushesTheYellowCubeTwentyCentimetresForAtLeastNineOfTenSeeds) {
  int successes = 0;
  for (int seed = 0; seed < 10; ++seed) {
    auto world = MakeWorld(100 + seed);
    const SceneObject* cube = scene_->FindObject("yellow_cube");
    const SceneObject* cabinet = scene_->FindObject("wooden_cabinet");
    const mjtNum* c = world->data()->xpos + 3 * cube->body_id;
    const double start[3] = {c[0], c[1], c[2]};
    const double d0 = mju_dist3(c, world->data()->xpos + 3 * cabinet->body_id);
    const std::string program =
        "minimize_l2_distance_reward(\"palm\", \"yellow_cube\")\n"
        "maximize_l2_distance_reward(\"yellow_cube\", \"wooden_cabinet\", distance=" +
        std::to_string(d0 + 0.2) + ", primary_reward=True)\n";
    MotionResult r = Run(*world, program, seed);
    const double moved = mju_dist3(start, world->data()->xpos + 3 * cube->body_id);
    const bool pushed = r.success && moved >= 0.17;
    successes += pushed;
    if (pushed) {
      EXPECT_NE(std::find(r.touched.begin(), r.touched.end(), "yellow_cube"), r.touched.end());
    }
    std::printf("seed %d: %s, %d steps, cube moved %.3f m, %.1f s wall\n", seed,
                MotionReasonName(r.reason), r.control_steps, moved, r.wall_time_s);
  }
  EXPECT_GE(successes, 9);
}

TEST_F(CabinetMotion, ALockedDoorStallsAfterTheImprovementWindow) {
  auto world = MakeWorld(7);
  const Articulation* door = scene_->FindArticulation("wooden_cabinet");
  // A lock the planner does not know about: the World holds the door shut.
  world->AddStepHook([door](World& w) {
    w.data()->qpos[door->qpos_adr] = 0;
    w.data()->qvel[w.model()->jnt_dofadr[door->joint_id]] = 0;
  });
  MotionSettings settings;
  settings.stop.min_steps = 60;
  settings.stop.window = 30;
  settings.max_attempts = 2;
  settings.retract.enabled = false;
  settings.sampling.num_rollouts = 20;
  MotionResult r = Run(*world, kOpenRightDoor, 7, settings);
  EXPECT_FALSE(r.success);
  // Ended for lack of progress, long before the step cap of each attempt.
  EXPECT_EQ(r.reason, MotionReason::kStalled);
  EXPECT_EQ(r.attempts, 2);
  EXPECT_GE(r.control_steps, 120);
  EXPECT_LT(r.control_steps, 2 * settings.max_steps_per_attempt);
  ASSERT_EQ(r.terms.size(), 2u);
  EXPECT_GT(r.terms[1].end_cost, 1.0);  // the door did not move
}

TEST_F(CabinetMotion, AnInvalidProgramIsReportedNotRun) {
  auto world = MakeWorld(1);
  MotionResult r = Run(*world, R"(minimize_l2_distance_reward("palm", "wooden_cabinet_handel", primary_reward=True))", 1);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, MotionReason::kInvalidProgram);
  EXPECT_NE(r.detail.find("wooden_cabinet_right_handle"), std::string::npos) << r.detail;
  EXPECT_EQ(r.control_steps, 0);
  EXPECT_EQ(world->data()->time, 0);
}

}  // namespace
}  // namespace replan
