// The motion controller's real-time mode: the planner on its own thread, the World at the wall
// clock's rate, and the lag reported.
#include "replan/control/plan_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "replan/control/motion_controller.h"
#include "replan/control/motion_json.h"
#include "replan/sim/world.h"

namespace replan {
namespace {

// The open hand to the cube on the counter, without carrying it.
constexpr char kReachCube[] = R"(reset_reward()
minimize_l2_distance_reward("palm", "yellow_cube", primary_reward=True)
execute_plan())";

class RealtimeMotion : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = Scene::Load("cabinet").release(); }
  static void TearDownTestSuite() { delete scene_; }
  static Scene* scene_;
};
Scene* RealtimeMotion::scene_ = nullptr;

MotionSettings RealtimeSettings(bool retract) {
  MotionSettings s;
  s.realtime = true;
  s.retract.enabled = retract;
  s.success_cost = 0.05;  // the palm within about 5 cm of the cube's centre
  s.sampling.num_threads = 1;
  return s;
}

TEST_F(RealtimeMotion, KeepsTheWorldAtTheWallClocksRateAndReportsHowOldThePlansWere) {
  World world(*scene_);
  MotionController controller(world, RealtimeSettings(false));
  const MotionResult r = controller.Run(kReachCube);
  EXPECT_TRUE(r.success) << MotionReasonName(r.reason) << " after " << r.control_steps << " steps";
  ASSERT_TRUE(r.realtime);
  const RealtimeStats& rt = r.realtime_stats;
  // Never ahead of the clock: the simulated time took at least as long in wall time.
  EXPECT_GE(r.wall_time_s, r.total_sim_time_s - 0.02);
  EXPECT_EQ(rt.control_steps, r.control_steps);
  EXPECT_GT(rt.plan_iterations, 0);
  EXPECT_GE(rt.mean_plan_age_s, 0);
  EXPECT_GE(rt.max_plan_age_s, rt.mean_plan_age_s);
  EXPECT_TRUE(std::isfinite(rt.max_plan_age_s));
  EXPECT_GE(rt.max_behind_s, 0);
  EXPECT_LE(rt.late_steps, rt.control_steps);
  EXPECT_LE(r.max_speed_ratio, 1.0);
}

TEST_F(RealtimeMotion, TheRetractChangesWhatThePlannerWorksOnWhileItRuns) {
  World world(*scene_);
  MotionController controller(world, RealtimeSettings(true));
  const MotionResult r = controller.Run(kReachCube);
  std::printf("%s", Summary(r).c_str());
  // Whether the reach itself succeeds depends on how far planning lags on a loaded machine
  // (plans 145 ms old with another test on the second core: it stalled 5.6 cm short); what is
  // asserted here is the retract after it, which runs either way.
  EXPECT_GT(r.control_steps, 0);
  // The retract's steps ran through the same planner thread after the program's.
  EXPECT_GT(r.realtime_stats.control_steps, r.control_steps);
  EXPECT_GT(r.total_sim_time_s, r.sim_time_s);
  EXPECT_GE(r.wall_time_s, r.total_sim_time_s - 0.02);
  // The hand left the cube for the retract pose.
  const mjtNum* palm = world.data()->site_xpos + 3 * scene_->robot().palm_site;
  EXPECT_LT(mju_dist3(palm, MotionSettings{}.retract.position.data()), 0.1);
}

TEST_F(RealtimeMotion, LockStepIsTheDefaultAndReportsNoRealtimeStatistics) {
  World world(*scene_);
  MotionSettings s;
  s.retract.enabled = false;
  s.success_cost = 0.05;
  s.sampling.num_threads = 1;
  MotionController controller(world, s);
  const MotionResult r = controller.Run(kReachCube);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.realtime);
  EXPECT_EQ(r.realtime_stats.control_steps, 0);
}

TEST_F(RealtimeMotion, TheResultSaysWhatTheRetractLeftOfThePrimaryTerm) {
  MotionSettings s;
  s.success_cost = 0.05;
  s.sampling.num_threads = 1;
  World world(*scene_);
  const MotionResult r = MotionController(world, s).Run(kReachCube);
  ASSERT_TRUE(r.success) << Summary(r);
  EXPECT_TRUE(r.retracted);
  ASSERT_EQ(r.terms.size(), 1u);
  // The palm left the cube for the retract pose: the reach's cost grew, as it must ...
  EXPECT_LE(r.terms[0].end_cost, s.success_cost);
  EXPECT_GT(r.terms[0].after_retract_cost, 0.2) << Summary(r);
  // ... and a term about where the hand is counts as held all the same.
  EXPECT_TRUE(r.held_after_retract);
  EXPECT_NE(Summary(r).find("after the retract"), std::string::npos) << Summary(r);
  // Without the retract, the cost after it is the cost at the end.
  World still(*scene_);
  s.retract.enabled = false;
  const MotionResult kept = MotionController(still, s).Run(kReachCube);
  EXPECT_FALSE(kept.retracted);
  EXPECT_EQ(kept.terms[0].after_retract_cost, kept.terms[0].end_cost);
  EXPECT_TRUE(kept.held_after_retract);
}

TEST_F(RealtimeMotion, AbandoningDearRolloutsLeavesTheLockStepMotionUnchanged) {
  // The planner cuts a rollout short once it costs more than a finished one; in lock-step the
  // World then goes through exactly the same states, for fewer planning physics steps.
  auto run = [](bool prune, World& world) {
    MotionSettings s;
    s.retract.enabled = true;
    s.success_cost = 0.05;
    s.sampling.num_threads = 2;
    s.sampling.prune_rollouts = prune;
    return MotionController(world, s).Run(kReachCube);
  };
  World pruned_world(*scene_), full_world(*scene_);
  const MotionResult pruned = run(true, pruned_world);
  const MotionResult full = run(false, full_world);
  EXPECT_TRUE(full.success);
  EXPECT_EQ(pruned.control_steps, full.control_steps);
  EXPECT_EQ(pruned.total_sim_time_s, full.total_sim_time_s);
  ASSERT_EQ(pruned.cost_curve.size(), full.cost_curve.size());
  for (size_t i = 0; i < full.cost_curve.size(); ++i) {
    EXPECT_EQ(pruned.cost_curve[i].total, full.cost_curve[i].total) << "sample " << i;
  }
  const mjData* a = pruned_world.data();
  const mjData* b = full_world.data();
  for (int i = 0; i < scene_->model()->nq; ++i) EXPECT_EQ(a->qpos[i], b->qpos[i]) << "qpos " << i;
  EXPECT_EQ(full.planner.pruned_rollouts, 0);
  EXPECT_GT(pruned.planner.pruned_rollouts, 0);
  EXPECT_LT(pruned.planner.rollout_steps, full.planner.rollout_steps);
  EXPECT_EQ(pruned.planner.rollouts, full.planner.rollouts);
}

TEST_F(RealtimeMotion, PlanningEveryFewControlStepsRunsAThirdOfTheIterations) {
  MotionSettings s;
  s.retract.enabled = false;
  s.success_cost = 0.05;
  s.sampling.num_threads = 1;
  s.plan_every = 3;
  World world(*scene_);
  const MotionResult r = MotionController(world, s).Run(kReachCube);
  ASSERT_TRUE(r.success) << Summary(r);
  ASSERT_EQ(r.attempts, 1);
  // One iteration at the first control step and at every third after it.
  EXPECT_EQ(r.planner.iterations, (r.control_steps + 2) / 3) << Summary(r);
  // The rollouts count what their physics did: the cube rests on the counter throughout.
  EXPECT_GT(r.planner.contacts, r.planner.rollout_steps / 2);
  EXPECT_GT(r.planner.solver_iterations, 0);
}

}  // namespace
}  // namespace replan
