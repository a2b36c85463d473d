// What WorldExecutor::Observe shows on the cabinet scene (headless rendering): depth that
// back-projects to where the objects really are, from the nominal camera and from a jittered
// variant; parts segmentation; the catalogue's joint data.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "replan/agent/observation.h"
#include "replan/agent/world_executor.h"
#include "replan/bench/task.h"
#include "replan/control/reward_program.h"

namespace replan {
namespace {

WorldExecutorSettings SmallImages() {
  WorldExecutorSettings settings;
  settings.image_width = 320;
  settings.image_height = 240;
  return settings;
}

// Centroid of the world points of the pixels `view` labels `name`, and how many there were.
std::array<double, 3> Centroid(const CameraView& view, const std::string& name, int* count) {
  int label = -1;
  for (size_t i = 0; i < view.objects.objects.size(); ++i) {
    if (view.objects.objects[i].name == name) label = static_cast<int>(i);
  }
  std::array<double, 3> sum{};
  *count = 0;
  if (label < 0) return sum;
  for (int y = 0; y < view.depth.height; ++y) {
    for (int x = 0; x < view.depth.width; ++x) {
      if (view.objects.At(x, y) != label) continue;
      const float d = view.depth.At(x, y);
      if (d >= view.depth.far_m * 0.999f) continue;
      const auto p = view.camera.BackProject(x, y, d);
      for (int i = 0; i < 3; ++i) sum[i] += p[i];
      ++*count;
    }
  }
  if (*count > 0) {
    for (double& v : sum) v /= *count;
  }
  return sum;
}

double Distance(const std::array<double, 3>& a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

class CabinetObservation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    executor_ = new WorldExecutor(LoadTask("t3"), 0, SmallImages());
    observation_ = new Observation(executor_->Observe({true, 2, true}));
  }
  static void TearDownTestSuite() {
    delete observation_;
    delete executor_;
  }
  static WorldExecutor* executor_;
  static Observation* observation_;
};
WorldExecutor* CabinetObservation::executor_ = nullptr;
Observation* CabinetObservation::observation_ = nullptr;

TEST_F(CabinetObservation, HoldsTheNominalViewTheVariantsAndTheWristView) {
  const Observation& o = *observation_;
  ASSERT_EQ(o.views.size(), 4u);  // nominal, two variants, wrist
  const CameraView& nominal = o.views[0];
  EXPECT_EQ(nominal.variant, "");
  EXPECT_EQ(nominal.camera.name, "scene");
  EXPECT_EQ(nominal.rgb.width, 320);
  EXPECT_EQ(nominal.depth.width, 320);
  EXPECT_EQ(nominal.objects.width, 320);
  EXPECT_EQ(nominal.parts.width, 320);
  EXPECT_EQ(o.views[1].variant, "jitter 0 (1x, depth noise 2 mm)");
  EXPECT_EQ(o.views[2].variant, "jitter 1 (0.75x, depth noise 4 mm)");
  EXPECT_EQ(o.views[2].rgb.width, 240);
  EXPECT_EQ(o.views[2].rgb.height, 180);
  EXPECT_EQ(o.views[2].camera.width, 240);
  EXPECT_EQ(o.views[2].depth.height, 180);
  // Each variant's camera is moved (<= 1.5 cm per axis) and turned (<= 1 degree).
  for (int v = 1; v <= 2; ++v) {
    const CameraModel& c = o.views[v].camera;
    double moved = 0;
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(c.pos[i] - nominal.camera.pos[i]), 0.015 + 1e-9);
      moved += std::abs(c.pos[i] - nominal.camera.pos[i]);
    }
    EXPECT_GT(moved, 0);
    const auto f = c.Forward(), f0 = nominal.camera.Forward();
    const double cosine = f[0] * f0[0] + f[1] * f0[1] + f[2] * f0[2];
    EXPECT_GE(cosine, std::cos(1.0 * M_PI / 180.0) - 1e-9);
    EXPECT_EQ(c.fovy_deg, nominal.camera.fovy_deg);
  }
  EXPECT_EQ(o.views[3].camera.name, executor_->world().scene().wrist_camera());
  EXPECT_EQ(o.views[3].variant, "");
  EXPECT_EQ(o.views[3].depth.width, 320);
  EXPECT_FALSE(o.Png().empty());
}

TEST_F(CabinetObservation, DepthBackProjectsOntoTheCubeFromTheNominalAndAJitteredView) {
  const World& world = executor_->world();
  const SceneObject* cube = world.scene().FindObject("yellow_cube");
  ASSERT_NE(cube, nullptr);
  const double* truth = world.data()->xpos + 3 * cube->body_id;
  std::vector<std::array<double, 3>> centroids;
  for (int v : {0, 2}) {
    int pixels = 0;
    const auto centroid = Centroid(observation_->views[v], "yellow_cube", &pixels);
    ASSERT_GT(pixels, 20) << "view " << v;
    // The visible faces of a 6 cm cube: their centroid is within half a side of its centre.
    EXPECT_LT(Distance(centroid, truth), 0.03)
        << "view " << v << " centroid " << centroid[0] << " " << centroid[1] << " "
        << centroid[2] << " truth " << truth[0] << " " << truth[1] << " " << truth[2];
    centroids.push_back(centroid);
  }
  // The same faces seen from the moved camera land on the same points (a camera model that
  // missed the jitter would be off by about 2 cm at this range).
  ASSERT_EQ(centroids.size(), 2u);
  EXPECT_LT(Distance(centroids[1], centroids[0].data()), 0.006);
}

TEST_F(CabinetObservation, PartsSegmentationLabelsTheDoors) {
  const CameraView& nominal = observation_->views[0];
  EXPECT_TRUE(nominal.parts.Contains("wooden_cabinet_right_door", 50));
  EXPECT_FALSE(nominal.parts.Contains("wooden_cabinet", 1));  // parts only, not whole objects
  EXPECT_TRUE(nominal.objects.Contains("wooden_cabinet", 50));
}

TEST_F(CabinetObservation, VariantsAreTheSameOnEveryLook) {
  Observation again = executor_->Observe({false, 2, false});
  ASSERT_EQ(again.views.size(), 3u);
  EXPECT_EQ(again.views[0].depth.width, 0);  // no geometry asked
  EXPECT_EQ(again.views[2].variant, "jitter 1 (0.75x)");
  for (int v = 1; v <= 2; ++v) {
    EXPECT_EQ(again.views[v].camera.pos, observation_->views[v].camera.pos);
    EXPECT_EQ(again.views[v].camera.rot, observation_->views[v].camera.rot);
    EXPECT_EQ(again.views[v].rgb.rgb, observation_->views[v].rgb.rgb);
  }
}

TEST(CatalogueEntries, CarryJointKindsValuesAndMobility) {
  WorldExecutor executor(LoadTask("t3"), 0, SmallImages());
  const auto objects = executor.Objects();
  const ObjectEntry* cabinet = nullptr;
  const ObjectEntry* cube = nullptr;
  for (const auto& o : objects) {
    if (o.name == "wooden_cabinet") cabinet = &o;
    if (o.name == "yellow_cube") cube = &o;
  }
  ASSERT_NE(cabinet, nullptr);
  ASSERT_NE(cube, nullptr);
  ASSERT_EQ(cabinet->joints.size(), 2u);
  EXPECT_EQ(cabinet->joints[0], "wooden_cabinet_right_door");
  EXPECT_EQ(cabinet->joint_kinds, (std::vector<std::string>{"hinge", "hinge"}));
  EXPECT_EQ(cabinet->joint_closed, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(cabinet->joint_open, (std::vector<double>{1.5, -1.5}));
  EXPECT_FALSE(cabinet->movable);
  EXPECT_TRUE(cube->movable);
  // The same catalogue without a World.
  const auto& scene = executor.world().scene();
  EXPECT_EQ(CatalogueEntries(scene, scene.objects()).size(), objects.size());
}

// A short motion with a short retract: the motion-end view shows the hand where the motion left
// it, not where the retract took it.
TEST(WorldExecutorMotionEnd, ShowsTheStateBeforeTheRetractOnceAMotionRan) {
  WorldExecutorSettings settings = SmallImages();
  settings.motion.max_attempts = 1;
  settings.motion.warmup_steps = 5;
  settings.motion.stop.min_steps = 30;
  settings.motion.max_steps_per_attempt = 30;
  settings.motion.retract.waypoint_steps = 20;
  settings.motion.retract.joint_steps = 20;
  settings.motion.retract.steps = 20;
  WorldExecutor executor(LoadTask("t3"), 0, settings);
  ObservationRequest request;
  request.motion_end = true;
  EXPECT_EQ(executor.Observe(request).views.size(), 1u);  // no motion yet
  ParseResult parsed = ParseRewardProgram(
      "minimize_l2_distance_reward(\"palm\", \"yellow_cube\", primary_reward=True)",
      executor.Names());
  ASSERT_TRUE(parsed.ok());
  executor.Execute(parsed.program());
  const Observation after = executor.Observe(request);
  ASSERT_EQ(after.views.size(), 2u);
  EXPECT_EQ(after.views[1].variant, kMotionEndVariant);
  EXPECT_FALSE(after.MotionEndPng().empty());
  // The two views differ (the arm is elsewhere) and the World was left where the retract put it.
  ASSERT_EQ(after.views[0].rgb.rgb.size(), after.views[1].rgb.rgb.size());
  EXPECT_NE(after.views[0].rgb.rgb, after.views[1].rgb.rgb);
  EXPECT_EQ(executor.Observe(request).views[0].rgb.rgb, after.views[0].rgb.rgb);
  EXPECT_EQ(executor.Observe({}).views.size(), 1u);  // only when asked
}

}  // namespace
}  // namespace replan
