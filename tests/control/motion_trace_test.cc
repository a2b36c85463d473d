// `replan motion --trace` lines: what each field reports.
#include <gtest/gtest.h>

#include <cmath>

#include "replan/control/motion_json.h"
#include "replan/sim/world.h"

namespace replan {
namespace {

TEST(MotionTrace, ALineReportsTheTargetThePalmTheObjectsAndTheArticulations) {
  auto scene = Scene::Load("cabinet");
  World world(*scene);
  mjData* d = world.data();
  // Turn the cube a quarter of a right angle and open the right door a little.
  const SceneObject& cube = *scene->FindObject("yellow_cube");
  mjtNum* q = d->qpos + cube.free_qpos_adr;
  q[3] = std::cos(M_PI / 16), q[6] = std::sin(M_PI / 16);
  const Articulation& door = *scene->FindArticulation("wooden_cabinet_right_door");
  d->qpos[door.qpos_adr] = 0.3;
  mj_forward(world.model(), d);
  HandMode closed;
  closed.gripper = 0;
  world.controller().SetGrasp(closed);
  Action target = world.controller().CurrentAction(d);
  target[2] -= 0.05;
  world.Step(target, 5);
  mj_kinematics(world.model(), d);

  const nlohmann::json line = MotionTraceLine(world, 2, 17);
  EXPECT_EQ(line["program"], 2);
  EXPECT_EQ(line["step"], 17);
  EXPECT_DOUBLE_EQ(line["time"].get<double>(), d->time);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(line["target"][i].get<double>(), target[i]);
  const Action palm = world.controller().CurrentAction(d);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(line["palm"][i].get<double>(), palm[i]);
  EXPECT_EQ(line["gripper_command"], 0.0);
  ASSERT_EQ(line["joint_fraction"].size(), static_cast<size_t>(kArmDof));
  for (const auto& f : line["joint_fraction"]) {
    EXPECT_GE(f.get<double>(), 0.0);
    EXPECT_LE(f.get<double>(), 1.0);
  }
  const auto& c = line["objects"]["yellow_cube"];
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(c["pos"][i].get<double>(), d->xpos[3 * cube.body_id + i]);
  }
  EXPECT_NEAR(c["yaw"].get<double>(), M_PI / 8, 0.02);
  EXPECT_NEAR(c["tilt"].get<double>(), 0.0, 0.02);
  EXPECT_FALSE(c["held"].get<bool>());
  EXPECT_FALSE(line["objects"].contains("wooden_cabinet"));  // only movable objects
  EXPECT_NEAR(line["articulations"]["wooden_cabinet_right_door"].get<double>(),
              d->qpos[door.qpos_adr], 1e-12);
}

}  // namespace
}  // namespace replan
