#include "replan/sim/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "replan/common/error.h"
#include "replan/sim/object_box.h"

namespace replan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kData = REPLAN_SOURCE_DIR "/tests/sim/data/";

// The message of the InputError that loading `package` throws, or "" if it loads.
std::string LoadError(const std::string& package) {
  try {
    Scene::Load(kData + package);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CabinetPackage, LoadsByNameWithCamerasAndObjects) {
  auto scene = Scene::Load("cabinet");
  EXPECT_EQ(scene->name(), "cabinet");
  EXPECT_EQ(scene->scene_camera(), "scene");
  EXPECT_EQ(scene->wrist_camera(), "wrist");
  EXPECT_EQ(scene->ObjectNames(),
            (std::vector<std::string>{"wooden_cabinet", "yellow_cube", "red_block"}));
  EXPECT_THAT(scene->catalogue_path(), HasSubstr("scenes/cabinet/catalogue.yaml"));
}

TEST(CabinetPackage, LoadsByFolderOrCatalogueFile) {
  EXPECT_EQ(Scene::Load(REPLAN_SOURCE_DIR "/scenes/cabinet")->name(), "cabinet");
  EXPECT_EQ(Scene::Load(REPLAN_SOURCE_DIR "/scenes/cabinet/catalogue.yaml")->name(), "cabinet");
}

TEST(CabinetPackage, HandleIsAGraspFrameSiteOfTheCabinet) {
  auto scene = Scene::Load("cabinet");
  const mjModel* m = scene->model();
  auto handle = scene->FindPoint("wooden_cabinet_right_handle");
  ASSERT_TRUE(handle.has_value());
  EXPECT_EQ(handle->kind, PointRef::Kind::kSite);
  EXPECT_EQ(handle->id, mj_name2id(m, mjOBJ_SITE, "wooden_cabinet_right_handle"));
  ASSERT_NE(handle->part, nullptr);
  EXPECT_TRUE(handle->part->grasp_frame);
  EXPECT_EQ(scene->objects()[handle->object].name, "wooden_cabinet");

  auto inside = scene->FindPoint("wooden_cabinet_inside");
  ASSERT_TRUE(inside.has_value());
  EXPECT_FALSE(inside->part->grasp_frame);
  // The inside is entered through the front, along the site's x axis (away from the robot).
  ASSERT_TRUE(inside->part->has_enter());
  EXPECT_EQ(inside->part->enter_axis, (std::array<double, 3>{1, 0, 0}));
  EXPECT_FALSE(handle->part->has_enter());

  auto palm = scene->FindPoint("palm");
  ASSERT_TRUE(palm.has_value());
  EXPECT_EQ(palm->id, scene->robot().palm_site);
  EXPECT_EQ(palm->object, -1);

  auto cube = scene->FindPoint("yellow_cube");
  ASSERT_TRUE(cube.has_value());
  EXPECT_EQ(cube->kind, PointRef::Kind::kBody);
  EXPECT_EQ(cube->id, mj_name2id(m, mjOBJ_BODY, "yellow_cube"));
  EXPECT_FALSE(scene->FindPoint("wooden_cabinet_handle").has_value());
}

TEST(CabinetPackage, ObjectNameStandsForItsFirstArticulation) {
  auto scene = Scene::Load("cabinet");
  const mjModel* m = scene->model();
  const Articulation* door = scene->FindArticulation("wooden_cabinet");
  ASSERT_NE(door, nullptr);
  EXPECT_EQ(door->name, "wooden_cabinet_right_door");
  EXPECT_EQ(door->joint_id, mj_name2id(m, mjOBJ_JOINT, "wooden_cabinet_right_hinge"));
  EXPECT_EQ(door->qpos_adr, m->jnt_qposadr[door->joint_id]);
  EXPECT_DOUBLE_EQ(door->closed, 0.0);
  EXPECT_DOUBLE_EQ(door->open, 1.5);
  const Articulation* left = scene->FindArticulation("wooden_cabinet_left_door");
  ASSERT_NE(left, nullptr);
  EXPECT_DOUBLE_EQ(left->open, -1.5);
  EXPECT_EQ(scene->FindArticulation("yellow_cube"), nullptr);
  EXPECT_EQ(scene->ArticulationNames(),
            (std::vector<std::string>{"wooden_cabinet", "wooden_cabinet_right_door",
                                      "wooden_cabinet_left_door"}));
}

TEST(CabinetPackage, PointNamesListPalmObjectsAndParts) {
  auto scene = Scene::Load("cabinet");
  EXPECT_EQ(scene->PointNames(),
            (std::vector<std::string>{"palm", "wooden_cabinet", "wooden_cabinet_right_handle",
                                      "wooden_cabinet_left_handle", "wooden_cabinet_inside",
                                      "yellow_cube", "red_block", "red_block_right_side",
                                      "red_block_left_side"}));
}

TEST(CabinetPackage, FreeObjectsAreMovableWithTheirBoxSizes) {
  auto scene = Scene::Load("cabinet");
  const mjModel* m = scene->model();
  const SceneObject* cube = scene->FindObject("yellow_cube");
  ASSERT_NE(cube, nullptr);
  EXPECT_TRUE(cube->movable);
  EXPECT_EQ(cube->free_qpos_adr, m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "yellow_cube_free")]);
  for (double h : cube->half_extents) EXPECT_NEAR(h, 0.03, 1e-9);
  EXPECT_EQ(cube->category, "cube");
  EXPECT_EQ(cube->colour, "yellow");

  const SceneObject* block = scene->FindObject("red_block");
  ASSERT_NE(block, nullptr);
  EXPECT_TRUE(block->movable);
  EXPECT_NEAR(block->half_extents[0], 0.022, 1e-9);
  EXPECT_NEAR(block->half_extents[1], 0.2, 1e-9);
  EXPECT_NEAR(block->half_extents[2], 0.022, 1e-9);
  EXPECT_EQ(block->description, "a long red wooden block");

  const SceneObject* cabinet = scene->FindObject("wooden_cabinet");
  ASSERT_NE(cabinet, nullptr);
  EXPECT_FALSE(cabinet->movable);
  EXPECT_EQ(cabinet->free_qpos_adr, -1);
  // Base, walls and top span 0.30 x 0.50 x 0.80 m; the closed doors and handles stick out in -x.
  EXPECT_NEAR(cabinet->half_extents[1], 0.25, 1e-9);
  EXPECT_NEAR(cabinet->half_extents[2], 0.40, 1e-9);
  EXPECT_GT(cabinet->half_extents[0], 0.15);
  EXPECT_LT(cabinet->half_extents[0], 0.25);
}

TEST(CabinetPackage, BodiesMapToTheirObjects) {
  auto scene = Scene::Load("cabinet");
  const mjModel* m = scene->model();
  const auto& names = scene->BodyObjectNames();
  ASSERT_EQ(static_cast<int>(names.size()), m->nbody);
  const int door = mj_name2id(m, mjOBJ_BODY, "wooden_cabinet_right_door");
  const int left_door = mj_name2id(m, mjOBJ_BODY, "wooden_cabinet_left_door");
  EXPECT_EQ(names[door], "wooden_cabinet");
  EXPECT_EQ(names[left_door], "wooden_cabinet");
  EXPECT_EQ(scene->objects()[scene->ObjectOfBody(door)].name, "wooden_cabinet");
  EXPECT_EQ(names[0], "");
  EXPECT_EQ(scene->ObjectOfBody(0), -1);
  const Robot& robot = scene->robot();
  for (int b = robot.first_body; b <= robot.last_body; ++b) {
    EXPECT_EQ(names[b], "") << "robot body " << b;
    EXPECT_EQ(scene->ObjectOfBody(b), -1);
  }
  const SceneObject* cabinet = scene->FindObject("wooden_cabinet");
  EXPECT_EQ(cabinet->body_ids.size(), 3u);
}

TEST(CabinetPackage, PointPositionReadsSitesAndBodies) {
  auto scene = Scene::Load("cabinet");
  const mjModel* m = scene->model();
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  auto cube = scene->PointPosition(d, *scene->FindPoint("yellow_cube"));
  EXPECT_NEAR(cube[0], 0.45, 1e-9);
  EXPECT_NEAR(cube[1], 0.22, 1e-9);
  EXPECT_NEAR(cube[2], 0.03, 1e-9);
  auto side = scene->PointPosition(d, *scene->FindPoint("red_block_right_side"));
  EXPECT_NEAR(side[0], 0.30, 1e-9);
  EXPECT_NEAR(side[1], -0.62, 1e-9);
  mj_deleteData(d);
}

TEST(RobotFromModel, ResolvesJointsActuatorsAndLimits) {
  auto scene = Scene::Load("cabinet");
  const mjModel* m = scene->model();
  const Robot& r = scene->robot();
  for (int i = 0; i < kArmDof; ++i) {
    const std::string joint = "joint" + std::to_string(i + 1);
    EXPECT_EQ(r.joint_id[i], mj_name2id(m, mjOBJ_JOINT, joint.c_str()));
    EXPECT_EQ(r.qpos_adr[i], m->jnt_qposadr[r.joint_id[i]]);
    EXPECT_EQ(r.dof_adr[i], m->jnt_dofadr[r.joint_id[i]]);
    EXPECT_LT(r.q_min[i], r.q_max[i]);
    EXPECT_DOUBLE_EQ(r.torque_max[i], i < 4 ? 87.0 : 12.0);
    EXPECT_DOUBLE_EQ(r.speed_max[i], i < 4 ? 2.175 : 2.61);
    EXPECT_GE(r.home[i], r.q_min[i]);
    EXPECT_LE(r.home[i], r.q_max[i]);
  }
  EXPECT_DOUBLE_EQ(r.q_min[3], -3.0718);
  EXPECT_DOUBLE_EQ(r.q_max[5], 3.7525);
  EXPECT_DOUBLE_EQ(r.home[3], -2.356);
  EXPECT_DOUBLE_EQ(r.finger_open_m, 0.04);
  EXPECT_EQ(r.gripper_actuator, mj_name2id(m, mjOBJ_ACTUATOR, "gripper"));
  EXPECT_EQ(r.palm_site, mj_name2id(m, mjOBJ_SITE, "palm"));
  EXPECT_EQ(r.hand_body, mj_name2id(m, mjOBJ_BODY, "hand"));
  EXPECT_EQ(r.base_body, mj_name2id(m, mjOBJ_BODY, "link0"));
  EXPECT_EQ(r.first_body, r.base_body);
  EXPECT_EQ(r.last_body, mj_name2id(m, mjOBJ_BODY, "right_finger"));
  EXPECT_TRUE(r.OwnsBody(mj_name2id(m, mjOBJ_BODY, "left_finger")));
  EXPECT_FALSE(r.OwnsBody(mj_name2id(m, mjOBJ_BODY, "yellow_cube")));
  EXPECT_NE(r.finger_qpos_adr[0], r.finger_qpos_adr[1]);
}

TEST(BoundingHalfExtents, BoundsRotatedAndChildGeomsInTheRootFrame) {
  char error[512] = "";
  mjModel* m = mj_loadXML((kData + "rotated_geoms.xml").c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const int root = mj_name2id(m, mjOBJ_BODY, "thing");
  const int arm = mj_name2id(m, mjOBJ_BODY, "thing_arm");
  auto box_only = BoundingHalfExtents(m, d, root, {root});
  EXPECT_NEAR(box_only[0], 0.2, 1e-9);
  EXPECT_NEAR(box_only[1], 0.1, 1e-9);
  EXPECT_NEAR(box_only[2], 0.3, 1e-9);
  auto with_arm = BoundingHalfExtents(m, d, root, {root, arm});
  EXPECT_NEAR(with_arm[0], (0.55 + 0.2) / 2, 1e-9);
  EXPECT_NEAR(with_arm[1], 0.1, 1e-9);
  EXPECT_NEAR(with_arm[2], 0.3, 1e-9);
  const int rod = mj_name2id(m, mjOBJ_BODY, "thing_rod");
  const int disc = mj_name2id(m, mjOBJ_BODY, "thing_disc");
  auto with_rod = BoundingHalfExtents(m, d, root, {root, rod, disc});
  EXPECT_NEAR(with_rod[0], 0.2, 1e-9);
  EXPECT_NEAR(with_rod[1], 0.27, 1e-9);
  EXPECT_NEAR(with_rod[2], 0.3, 1e-9);
  auto disc_only = BoundingHalfExtents(m, d, disc, {disc});
  EXPECT_NEAR(disc_only[0], 0.1, 1e-9);
  EXPECT_NEAR(disc_only[1], 0.1, 1e-9);
  EXPECT_NEAR(disc_only[2], 0.01, 1e-9);
  mj_deleteData(d);
  mj_deleteModel(m);
}

// Each broken package under tests/sim/data/ fails with file:line, the offending name and a hint.
TEST(SceneErrors, MissingRequiredFieldNamesTheKeyAndObject) {
  EXPECT_THAT(LoadError("missing_colour.yaml"),
              AllOf(HasSubstr("tests/sim/data/missing_colour.yaml:6:"),
                    HasSubstr("object 'yellow_cube'"), HasSubstr("missing required key 'colour'")));
}

TEST(SceneErrors, IllTypedStringFieldSaysWhatWasExpected) {
  EXPECT_THAT(LoadError("wrong_type_string.yaml"),
              AllOf(HasSubstr("wrong_type_string.yaml:4:"), HasSubstr("cameras"),
                    HasSubstr("'scene' must be a non-empty string, not a list")));
}

TEST(SceneErrors, IllTypedNumberFieldShowsTheValue) {
  EXPECT_THAT(LoadError("wrong_type_number.yaml"),
              AllOf(HasSubstr("wrong_type_number.yaml:11:"), HasSubstr("object 'wooden_cabinet'"),
                    HasSubstr("articulation 'right_door'"),
                    HasSubstr("'closed' must be a number, not 'shut'")));
}

TEST(SceneErrors, UnknownKeyListsTheValidKeys) {
  EXPECT_THAT(LoadError("unknown_key.yaml"),
              AllOf(HasSubstr("unknown_key.yaml:8:"), HasSubstr("object 'yellow_cube'"),
                    HasSubstr("unknown key 'color' (did you mean 'colour'?)"),
                    HasSubstr("valid keys: name, category, colour, description, body, parts, "
                              "articulations")));
}

TEST(SceneErrors, NameThatIsNotSnakeCaseGetsASnakeCaseSuggestion) {
  EXPECT_THAT(LoadError("not_snake_case.yaml"), AllOf(HasSubstr("not_snake_case.yaml:6:"),
                                                      HasSubstr("'YellowCube' is not snake_case"),
                                                      HasSubstr("did you mean 'yellow_cube'?")));
}

TEST(SceneErrors, DuplicateObjectNameCitesTheFirstUse) {
  EXPECT_THAT(
      LoadError("duplicate_object.yaml"),
      AllOf(HasSubstr("duplicate_object.yaml:10:"),
            HasSubstr("name 'yellow_cube' is already used by object 'yellow_cube' (line 6)")));
}

TEST(SceneErrors, ObjectNameCollidingWithAPartFullNameIsRejected) {
  EXPECT_THAT(LoadError("duplicate_full_name.yaml"),
              AllOf(HasSubstr("duplicate_full_name.yaml:12:"),
                    HasSubstr("name 'red_block_right_side' is already used by part 'right_side' of "
                              "object 'red_block' (line 11)")));
}

TEST(SceneErrors, UnknownBodySuggestsClosestBodies) {
  EXPECT_THAT(LoadError("body_not_found.yaml"),
              AllOf(HasSubstr("body_not_found.yaml:9:"), HasSubstr("object 'yellow_cube'"),
                    HasSubstr("body 'yelow_cube' not found in ../../../scenes/cabinet/scene.xml"),
                    HasSubstr("closest bodies: yellow_cube")));
}

TEST(SceneErrors, UnknownSiteSuggestsTheObjectsSites) {
  EXPECT_THAT(LoadError("site_not_found.yaml"),
              AllOf(HasSubstr("site_not_found.yaml:11:"),
                    HasSubstr("object 'wooden_cabinet': part 'right_handle': site 'cab_handle' not "
                              "found in ../../../scenes/cabinet/scene.xml; closest sites: "),
                    HasSubstr("wooden_cabinet_right_handle")));
}

TEST(SceneErrors, SiteOfAnotherObjectIsRejected) {
  EXPECT_THAT(LoadError("site_on_other_object.yaml"),
              AllOf(HasSubstr("site_on_other_object.yaml:11:"), HasSubstr("part 'side'"),
                    HasSubstr("site 'red_block_right_side' is on body 'red_block', which is not "
                              "part of object 'yellow_cube'")));
}

TEST(SceneErrors, UnknownJointSuggestsTheObjectsJoints) {
  EXPECT_THAT(LoadError("joint_not_found.yaml"),
              AllOf(HasSubstr("joint_not_found.yaml:11:"), HasSubstr("articulation 'right_door'"),
                    HasSubstr("joint 'wooden_cabinet_right_hing' not found"),
                    HasSubstr("closest joints: wooden_cabinet_right_hinge")));
}

TEST(SceneErrors, UnknownCameraSuggestsClosestCameras) {
  EXPECT_THAT(LoadError("camera_not_found.yaml"),
              AllOf(HasSubstr("camera_not_found.yaml:4:"), HasSubstr("camera 'wirst' not found"),
                    HasSubstr("closest cameras: wrist")));
}

TEST(SceneErrors, ArticulationOnAFreeJointIsRejected) {
  EXPECT_THAT(LoadError("joint_not_hinge.yaml"),
              AllOf(HasSubstr("joint_not_hinge.yaml:11:"), HasSubstr("articulation 'slide'"),
                    HasSubstr("joint 'yellow_cube_free' is a free joint; expected a hinge or "
                              "slide joint")));
}

TEST(SceneErrors, ArticulationValueOutsideTheJointRangeIsRejected) {
  EXPECT_THAT(
      LoadError("value_out_of_range.yaml"),
      AllOf(HasSubstr("value_out_of_range.yaml:11:"), HasSubstr("articulation 'right_door'"),
            HasSubstr("open value 2 is outside the range [0, 1.75] of joint "
                      "'wooden_cabinet_right_hinge'")));
}

TEST(SceneErrors, EqualClosedAndOpenValuesAreRejected) {
  EXPECT_THAT(LoadError("equal_values.yaml"),
              AllOf(HasSubstr("equal_values.yaml:11:"), HasSubstr("articulation 'right_door'"),
                    HasSubstr("open value 0.5 equals the closed value")));
}

TEST(SceneErrors, AWayInThatIsNotAnAxisListsTheAxes) {
  EXPECT_THAT(LoadError("bad_enter.yaml"),
              AllOf(HasSubstr("bad_enter.yaml:11:"), HasSubstr("part 'inside'"),
                    HasSubstr("enter 'front' must be an axis of site 'wooden_cabinet_inside': "
                              "x, -x, y, -y, z or -z")));
}

TEST(SceneErrors, UnknownGraspKindListsTheValidKinds) {
  EXPECT_THAT(LoadError("bad_grasp.yaml"),
              AllOf(HasSubstr("bad_grasp.yaml:11:"), HasSubstr("part 'right_handle'"),
                    HasSubstr("grasp 'side' must be one of: frame, top")));
}

TEST(SceneErrors, ObjectOnARobotBodyIsRejected) {
  EXPECT_THAT(LoadError("robot_body.yaml"),
              AllOf(HasSubstr("robot_body.yaml:9:"), HasSubstr("object 'arm_link'"),
                    HasSubstr("body 'link3' belongs to the robot")));
}

TEST(SceneErrors, ObjectInsideAnotherObjectIsRejected) {
  EXPECT_THAT(LoadError("nested_object.yaml"),
              AllOf(HasSubstr("nested_object.yaml:13:"), HasSubstr("object 'right_door'"),
                    HasSubstr("body 'wooden_cabinet_right_door' is already part of object "
                              "'wooden_cabinet'")));
}

TEST(SceneErrors, MissingModelFileIsNamed) {
  EXPECT_THAT(LoadError("missing_model.yaml"),
              AllOf(HasSubstr("missing_model.yaml:3:"),
                    HasSubstr("model file 'no_such_scene.xml' not found")));
}

TEST(SceneErrors, MujocoLoadErrorIsPassedThroughWithTheFile) {
  EXPECT_THAT(LoadError("broken_model"),
              AllOf(HasSubstr("tests/sim/data/broken_model/catalogue.yaml:3:"),
                    HasSubstr("MuJoCo could not load tests/sim/data/broken_model/scene.xml"),
                    HasSubstr("unrecognized attribute: 'sise'"), HasSubstr("line 3")));
}

TEST(SceneErrors, YamlSyntaxErrorNamesFileAndLine) {
  EXPECT_THAT(LoadError("yaml_syntax.yaml"),
              AllOf(HasSubstr("yaml_syntax.yaml:5:"), HasSubstr("end of map flow not found")));
}

TEST(SceneErrors, UnknownSceneNameSuggestsClosestScenes) {
  std::string message;
  try {
    Scene::Load("cabinett");
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_THAT(message,
              AllOf(HasSubstr("scene 'cabinett' not found"), HasSubstr("closest scenes: cabinet")));
}

TEST(SceneErrors, ScenesFolderFromTheEnvironmentIsSearchedFirst) {
  ASSERT_EQ(setenv("REPLAN_SCENES", kData.c_str(), 1), 0);
  std::string message;
  try {
    Scene::Load("broken_model");
  } catch (const InputError& e) {
    message = e.what();
  }
  unsetenv("REPLAN_SCENES");
  EXPECT_THAT(message, HasSubstr("broken_model/catalogue.yaml:3:"));
}

TEST(RobotFromModelErrors, MissingArmElementIsNamedWithTheFile) {
  EXPECT_THAT(LoadError("no_robot"), AllOf(HasSubstr("tests/sim/data/no_robot/scene.xml"),
                                           HasSubstr("robot: joint 'joint1' not found")));
}

}  // namespace
}  // namespace replan
