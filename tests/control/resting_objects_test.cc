// Resting objects frozen in rollouts: which are chosen, how they are held, when they thaw.
#include "replan/control/resting_objects.h"

#include <gtest/gtest.h>

#include <vector>

#include "replan/control/motion_controller.h"
#include "replan/control/motion_json.h"

#include "cabinet_fixture.h"

namespace replan {
namespace {

using RestingOnCabinet = CabinetFixture;

int ObjectIndex(const Scene& scene, const std::string& name, const RestingObjects& resting) {
  // Objects are numbered in body order: count the free objects before this one's body.
  const mjModel* m = scene.model();
  const int body = scene.FindObject(name)->body_id;
  int index = 0;
  for (int b = 1; b < body; ++b) {
    if (m->body_jntnum[b] > 0 && m->jnt_type[m->body_jntadr[b]] == mjJNT_FREE) ++index;
  }
  EXPECT_LT(index, resting.num_objects());
  return index;
}

TEST_F(RestingOnCabinet, ObjectsAtRestOutOfReachAreFrozenAndHeldWhereTheyRest) {
  const mjModel* m = scene_->model();
  RestingObjects resting(m, {});
  ASSERT_TRUE(resting.Available());
  mjData* d = world_->data();
  mj_forward(m, d);
  std::vector<char> frozen;
  EXPECT_EQ(resting.Select(d, frozen), resting.num_objects());  // both rest far from the hand

  // Frozen, the objects lose their contact with the counter, and the hold puts them back.
  mjModel* wm = mj_copyModel(nullptr, m);
  mjData* wd = mj_makeData(wm);
  mjData* start = mj_makeData(wm);
  resting.Prepare(wm);
  resting.Apply(wm, frozen);
  CopyDynamicState(m, d, wd);
  CopyDynamicState(m, d, start);
  const int cube = scene_->FindObject("yellow_cube")->body_id;
  const int qadr = m->jnt_qposadr[m->body_jntadr[cube]];
  RestingObjects::Centres centres;
  for (int i = 0; i < 50; ++i) {
    mj_step(wm, wd);
    EXPECT_EQ(resting.Hold(wm, wd, start, frozen, centres), 0);
  }
  for (int k = 0; k < 7; ++k) EXPECT_EQ(wd->qpos[qadr + k], start->qpos[qadr + k]) << k;
  mj_forward(wm, wd);
  for (int c = 0; c < wd->ncon; ++c) {
    const int b1 = wm->geom_bodyid[wd->contact[c].geom1], b2 = wm->geom_bodyid[wd->contact[c].geom2];
    EXPECT_TRUE(b1 != cube && b2 != cube) << "the frozen cube still touches body " << (b1 == cube ? b2 : b1);
  }
  mj_deleteData(start);
  mj_deleteData(wd);
  mj_deleteModel(wm);
}

TEST_F(RestingOnCabinet, AnObjectThatMovesOrIsNearTheHandIsNotFrozenAndAFrozenOneThaws) {
  const mjModel* m = scene_->model();
  RestingObjects resting(m, {});
  mjData* d = world_->data();
  const int cube_body = scene_->FindObject("yellow_cube")->body_id;
  const int qadr = m->jnt_qposadr[m->body_jntadr[cube_body]];
  const int vadr = m->jnt_dofadr[m->body_jntadr[cube_body]];
  const int cube = ObjectIndex(*scene_, "yellow_cube", resting);
  std::vector<char> frozen;

  d->qvel[vadr + 2] = -0.1;  // falling
  mj_forward(m, d);
  resting.Select(d, frozen);
  EXPECT_FALSE(frozen[cube]);
  d->qvel[vadr + 2] = 0;

  // At rest but just under the palm: within reach, not frozen.
  const double rest[3] = {d->qpos[qadr], d->qpos[qadr + 1], d->qpos[qadr + 2]};
  const mjtNum* palm = d->site_xpos + 3 * scene_->robot().palm_site;
  const double under_palm[3] = {palm[0], palm[1], palm[2] - 0.08};
  mju_copy3(d->qpos + qadr, under_palm);
  mj_forward(m, d);
  resting.Select(d, frozen);
  EXPECT_FALSE(frozen[cube]);

  // Frozen where it rests; once the hand is near it (here: it is found near the hand), it thaws
  // and is no longer put back.
  mju_copy3(d->qpos + qadr, rest);
  mj_forward(m, d);
  resting.Select(d, frozen);
  ASSERT_TRUE(frozen[cube]);
  mjModel* wm = mj_copyModel(nullptr, m);
  mjData* wd = mj_makeData(wm);
  resting.Prepare(wm);
  resting.Apply(wm, frozen);
  CopyDynamicState(m, d, wd);
  mju_copy3(wd->qpos + qadr, under_palm);
  mj_kinematics(wm, wd);
  RestingObjects::Centres centres;
  EXPECT_EQ(resting.Hold(wm, wd, d, frozen, centres), 1);
  EXPECT_FALSE(frozen[cube]);
  EXPECT_EQ(wd->qpos[qadr], under_palm[0]);
  mj_deleteData(wd);
  mj_deleteModel(wm);
}

TEST_F(RestingOnCabinet, AMotionWithFrozenObjectsSucceedsWithFewerContactsInItsRollouts) {
  constexpr char kReachBlock[] = R"(minimize_l2_distance_reward("palm", "red_block", primary_reward=True))";
  auto run = [&](bool freeze) {
    World world(*scene_);
    MotionSettings s;
    s.retract.enabled = false;
    s.success_cost = 0.05;
    s.sampling.num_threads = 1;
    s.sampling.freeze_resting_objects = freeze;
    return MotionController(world, s).Run(kReachBlock);
  };
  const MotionResult full = run(false);
  const MotionResult frozen = run(true);
  ASSERT_TRUE(full.success) << Summary(full);
  ASSERT_TRUE(frozen.success) << Summary(frozen);
  EXPECT_EQ(full.planner.frozen_objects, 0);
  EXPECT_GT(frozen.planner.frozen_objects, 0);
  // The cube far from the block rests frozen: its four contacts with the counter are gone.
  const double full_per_step = double(full.planner.contacts) / full.planner.rollout_steps;
  const double frozen_per_step = double(frozen.planner.contacts) / frozen.planner.rollout_steps;
  EXPECT_LT(frozen_per_step, full_per_step - 2) << full_per_step << " vs " << frozen_per_step;
}

}  // namespace
}  // namespace replan
