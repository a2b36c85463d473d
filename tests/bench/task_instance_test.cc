// Seeded initial states: the same seed gives the same state bit for bit, different seeds move
// objects within the declared ranges and vary the crate's colour; objects start at rest.
#include "replan/bench/task_instance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "replan/common/error.h"
#include "replan/sim/renderer.h"

namespace replan {
namespace {

std::vector<mjtNum> Qpos(const World& world) {
  return {world.data()->qpos, world.data()->qpos + world.model()->nq};
}

TEST(TaskInstance, TheSameSeedGivesTheSameStateBitForBit) {
  const Task task = LoadTask("t6");
  World a(*task.scene), b(*task.scene);
  TaskInstance ia(task, a), ib(task, b);
  ia.Reset(11);
  ib.Reset(5);
  ib.Reset(11);  // a used World, reset again
  EXPECT_EQ(Qpos(a), Qpos(b));
  EXPECT_EQ(std::vector<mjtNum>(a.data()->qvel, a.data()->qvel + a.model()->nv),
            std::vector<mjtNum>(b.data()->qvel, b.data()->qvel + b.model()->nv));
  EXPECT_EQ(ia.colours(), ib.colours());
}

TEST(TaskInstance, DifferentSeedsMoveObjectsWithinTheirRanges) {
  const Task task = LoadTask("t1");
  World world(*task.scene);
  TaskInstance instance(task, world);
  const SceneObject* cube = task.scene->FindObject("yellow_cube");
  const mjtNum* home = task.scene->model()->qpos0 + cube->free_qpos_adr;  // 0.45, 0.22
  std::set<double> xs;
  for (uint64_t seed = 0; seed < 8; ++seed) {
    instance.Reset(seed);
    const mjtNum* q = world.data()->qpos + cube->free_qpos_adr;
    xs.insert(q[0]);
    EXPECT_LE(std::abs(q[0] - home[0]), 0.04 + 0.003);  // range plus settling
    EXPECT_LE(std::abs(q[1] - home[1]), 0.04 + 0.003);
    EXPECT_NEAR(q[2], 0.03, 0.003);  // on the floor
  }
  EXPECT_EQ(xs.size(), 8u);
}

const std::string kData = std::string(REPLAN_SOURCE_DIR) + "/tests/bench/data/";

// The deepest penetration (m, >= 0) of any contact involving `body`.
double DeepestContact(const World& world, int body) {
  double deepest = 0;
  const mjData* d = world.data();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const mjModel* m = world.model();
    if (m->geom_bodyid[c.geom1] == body || m->geom_bodyid[c.geom2] == body) {
      deepest = std::max(deepest, -c.dist);
    }
  }
  return deepest;
}

TEST(TaskInstance, ADrawThatPutsAnObjectInsideAnotherIsDrawnAgain) {
  // The cube's range reaches 3.5 cm into the cabinet's base (its front face at x = 0.61).
  const Task task = LoadTask(kData + "crowded_cube.yaml");
  World world(*task.scene);
  TaskInstance instance(task, world);
  const SceneObject* cube = task.scene->FindObject("yellow_cube");
  int near_the_base = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    instance.Reset(seed);
    const mjtNum* q = world.data()->qpos + cube->free_qpos_adr;
    EXPECT_LE(q[0] + 0.03, 0.61 + 0.001) << seed;  // not inside the base (settled out of it)
    EXPECT_GE(q[0], 0.585 - 0.03 - 0.001) << seed;
    EXPECT_NEAR(q[2], 0.03, 0.003) << seed;  // still on the floor, not thrown
    EXPECT_LT(DeepestContact(world, cube->body_id), 0.001) << seed;
    if (q[0] > 0.575) ++near_the_base;
  }
  EXPECT_GT(near_the_base, 0);  // the draws still use the part of the range that fits
}

TEST(TaskInstance, AnObjectInsideAnotherInEveryDrawIsAnErrorNamingBoth) {
  const Task task = LoadTask(kData + "buried_cube.yaml");
  World world(*task.scene);
  TaskInstance instance(task, world);
  try {
    instance.Reset(3);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("buried_cube.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("seed 3"), std::string::npos) << message;
    EXPECT_NE(message.find("'yellow_cube' starts"), std::string::npos) << message;
    EXPECT_NE(message.find("inside 'wooden_cabinet'"), std::string::npos) << message;
  }
}

TEST(TaskInstance, EveryBenchmarkTaskStartsWithNothingInsideAnything) {
  for (const char* id : {"t1", "t2", "t3", "t4", "t5", "t6", "t7", "t8"}) {
    const Task task = LoadTask(id);
    World world(*task.scene);
    TaskInstance instance(task, world);
    for (uint64_t seed = 0; seed < 20; ++seed) {
      EXPECT_NO_THROW(instance.Reset(seed)) << id << " seed " << seed;
    }
  }
}

// The settle lets objects come to rest, a few mm at most; an object thrown during it (as MuJoCo
// 2.2.2's box-box collider once threw the kettle's thin base plate off a much larger counter
// block, reporting contacts at the block's far corners 0.5-0.9 m deep) starts the task from a
// state its file does not describe.
TEST(TaskInstance, EveryBenchmarkObjectSettlesWhereItsDrawPutIt) {
  for (const char* id : {"t1", "t2", "t3", "t4", "t5", "t6", "t7", "t8"}) {
    const Task task = LoadTask(id);
    Task drawn_only = task;
    drawn_only.settle_s = 0;
    World settled_world(*task.scene);
    TaskInstance settled(task, settled_world);
    World drawn_world(*task.scene);
    TaskInstance drawn(drawn_only, drawn_world);
    for (uint64_t seed = 0; seed < 20; ++seed) {
      drawn.Reset(seed);
      settled.Reset(seed);
      for (const SceneObject& obj : task.scene->objects()) {
        if (obj.free_qpos_adr < 0) continue;
        const mjtNum* a = drawn_world.data()->qpos + obj.free_qpos_adr;
        const mjtNum* b = settled_world.data()->qpos + obj.free_qpos_adr;
        const double moved = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
        EXPECT_LT(moved, 0.01) << id << " seed " << seed << ": '" << obj.name << "'";
      }
    }
  }
}

TEST(TaskInstance, ObjectsStartAtRest) {
  const Task task = LoadTask("t7");
  World world(*task.scene);
  TaskInstance instance(task, world);
  instance.Reset(2);
  EXPECT_EQ(world.data()->time, 0);
  for (int i = 0; i < world.model()->nv; ++i) EXPECT_LT(std::abs(world.data()->qvel[i]), 0.05) << i;
}

TEST(TaskInstance, TheCratesColourVariesWithTheSeedAndTheWrongCubeStartsInIt) {
  const Task task = LoadTask("t7");
  World world(*task.scene);
  TaskInstance instance(task, world);
  const Predicate wrong_in_crate = Predicate::Parse(
      "(same_colour(red_cube, crate) and inside(yellow_cube, crate) and not inside(red_cube, "
      "crate)) or "
      "(same_colour(yellow_cube, crate) and inside(red_cube, crate) and not inside(yellow_cube, "
      "crate))",
      *task.scene);
  const int crate = 0;
  ASSERT_EQ(task.scene->objects()[crate].name, "crate");
  const int material = mj_name2id(world.model(), mjOBJ_MATERIAL, "crate_colour");
  std::set<std::string> seen;
  for (uint64_t seed = 0; seed < 8; ++seed) {
    SCOPED_TRACE(seed);
    instance.Reset(seed);
    const std::string colour = instance.colours()[crate];
    seen.insert(colour);
    EXPECT_EQ(instance.Objects()[crate].colour, colour);
    EXPECT_FLOAT_EQ(world.model()->mat_rgba[4 * material], TaskColourRgba(colour)[0]);
    EXPECT_TRUE(wrong_in_crate.Evaluate(world, nullptr, &instance.colours()));
    EXPECT_FALSE(instance.Succeeded());
  }
  EXPECT_EQ(seen, (std::set<std::string>{"red", "yellow"}));
  // The planner's model keeps the catalogue's look.
  EXPECT_FLOAT_EQ(task.scene->model()->mat_rgba[4 * material + 1], 0.1f);
}

TEST(TaskInstance, VisibleCountsSegmentationPixelsFromTheSceneCamera) {
  const Task task = LoadTask("t5");
  World world(*task.scene);
  TaskInstance instance(task, world);
  instance.Reset(0);
  Renderer renderer(world.model(), 320, 240);
  const Predicate cube = Predicate::Parse("visible(blue_cube)", *task.scene);
  const Predicate cabinet = Predicate::Parse("visible(wooden_cabinet, 200)", *task.scene);
  EXPECT_FALSE(cube.Evaluate(world, &renderer));  // behind the closed doors
  EXPECT_TRUE(cabinet.Evaluate(world, &renderer));
  EXPECT_FALSE(instance.Succeeded(&renderer));
}

}  // namespace
}  // namespace replan
