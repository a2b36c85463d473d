// The motion controller's planner is made once per World and reset for every program.
#include "replan/control/motion_controller.h"

#include <gtest/gtest.h>

#include "replan/sim/world.h"

namespace replan {
namespace {

constexpr char kReachCube[] = R"(reset_reward()
minimize_l2_distance_reward("palm", "yellow_cube", primary_reward=True)
execute_plan())";
constexpr char kToTheHandle[] = R"(reset_reward()
minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle", primary_reward=True)
execute_plan())";

class MotionControllerReuse : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = Scene::Load("cabinet").release(); }
  static void TearDownTestSuite() { delete scene_; }
  static Scene* scene_;
};
Scene* MotionControllerReuse::scene_ = nullptr;

TEST_F(MotionControllerReuse, AProgramAfterOthersRunsAsWithANewController) {
  MotionSettings s;
  s.success_cost = 0.05;
  s.retract.enabled = false;
  s.sampling.num_threads = 2;
  s.sampling.seed = 3;
  s.max_attempts = 1;
  s.max_steps_per_attempt = 120;  // whether the programs succeed does not matter here
  // One controller runs a program, then a second from where the first left the arm ...
  World reused_world(*scene_);
  MotionController reused(reused_world, s);
  const MotionResult first = reused.Run(kReachCube);
  ASSERT_GT(first.control_steps, 0);
  World fresh_world(*scene_);
  fresh_world.RestoreState(reused_world.SaveState());
  const MotionResult again = reused.Run(kToTheHandle);
  // ... and a new controller runs the second from the same state: the planner, reset for the
  // program, plans exactly as a new one does.
  const MotionResult fresh = MotionController(fresh_world, s).Run(kToTheHandle);
  EXPECT_EQ(again.control_steps, fresh.control_steps);
  EXPECT_EQ(again.reason, fresh.reason);
  EXPECT_EQ(again.planner.rollouts, fresh.planner.rollouts);
  ASSERT_EQ(again.terms.size(), fresh.terms.size());
  EXPECT_EQ(again.terms[0].end_cost, fresh.terms[0].end_cost);
  const mjModel* m = reused_world.model();
  for (int i = 0; i < m->nq; ++i) {
    EXPECT_EQ(reused_world.data()->qpos[i], fresh_world.data()->qpos[i]) << "qpos " << i;
  }
}

TEST_F(MotionControllerReuse, AProgramWhosePrimaryIsMetOnceTheArmHasWithdrawnSucceeds) {
  // The program cannot declare success (its steps end before the warm-up does), so only the
  // World after the retract can say whether what it asked for holds.
  MotionSettings s;
  s.sampling.num_threads = 2;
  s.sampling.seed = 1;
  s.max_attempts = 1;
  s.max_steps_per_attempt = 5;
  s.warmup_steps = 20;
  s.retract.steps = 30;
  s.retract.waypoint_steps = 15;
  s.retract.joint_steps = 20;
  // The right door is shut at the start, and nothing opens it.
  constexpr char kKeepItShut[] =
      R"(set_joint_fraction_reward("wooden_cabinet_right_door", 0, primary_reward=True))";
  World world(*scene_);
  const MotionResult met = MotionController(world, s).Run(kKeepItShut);
  EXPECT_TRUE(met.success);
  EXPECT_TRUE(met.met_by_retract);
  EXPECT_EQ(met.reason, MotionReason::kConverged);
  EXPECT_NE(met.detail.find("retract"), std::string::npos) << met.detail;
  EXPECT_NE(met.detail.find("timeout"), std::string::npos) << met.detail;
  EXPECT_TRUE(met.held_after_retract);
  // Asked to open it, the same short program fails: the door is still shut after the retract.
  constexpr char kOpenIt[] =
      R"(set_joint_fraction_reward("wooden_cabinet_right_door", 1, primary_reward=True))";
  World shut(*scene_);
  const MotionResult unmet = MotionController(shut, s).Run(kOpenIt);
  EXPECT_FALSE(unmet.success);
  EXPECT_FALSE(unmet.met_by_retract);
  EXPECT_EQ(unmet.reason, MotionReason::kTimeout);
  // And with the rule off, a program that ran out of steps stays a failure whatever follows.
  s.success_after_retract = false;
  World off(*scene_);
  const MotionResult strict = MotionController(off, s).Run(kKeepItShut);
  EXPECT_FALSE(strict.success);
  EXPECT_FALSE(strict.met_by_retract);
  EXPECT_EQ(strict.reason, MotionReason::kTimeout);
}

}  // namespace
}  // namespace replan
