#include "replan/sim/renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "replan/common/error.h"
#include "replan/sim/image.h"
#include "replan/sim/scene.h"
#include "replan/sim/video_writer.h"

namespace replan {
namespace {

namespace fs = std::filesystem;

// A temporary directory removed with the test.
class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/replan-render-test-XXXXXX";
    path_ = mkdtemp(name);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// The cabinet scene with the arm at its home pose, after mj_forward.
class CabinetRender : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = Scene::Load("cabinet");
    data_ = mj_makeData(scene_->model());
    for (int j = 0; j < kArmDof; ++j) {
      data_->qpos[scene_->robot().qpos_adr[j]] = scene_->robot().home[j];
    }
    mj_forward(scene_->model(), data_);
  }
  void TearDown() override { mj_deleteData(data_); }

  std::unique_ptr<Scene> scene_;
  mjData* data_ = nullptr;
};

// A plane `distance_m` in front of a camera looking straight down at it.
constexpr char kPlaneModel[] = R"(
<mujoco>
  <visual><global offwidth="320" offheight="240"/><quality offsamples="0" shadowsize="0"/></visual>
  <worldbody>
    <geom name="ground" type="plane" size="5 5 0.1" rgba="0.5 0.5 0.5 1"/>
    <body name="box" pos="0.3 0.1 0.1"><geom type="box" size="0.1 0.1 0.1"/></body>
    <camera name="down" pos="0 0 1.5" xyaxes="1 0 0 0 1 0" fovy="40"/>
  </worldbody>
</mujoco>)";

mjModel* LoadXmlString(const std::string& xml, const TempDir& dir) {
  const std::string path = dir.File("model.xml");
  std::ofstream(path) << xml;
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  EXPECT_NE(m, nullptr) << error;
  return m;
}

// Pixel (u, v) where world point `p` appears in `camera` of a w x h image (y = 0 at the top).
std::array<double, 2> Project(const mjModel* m, const mjData* d, int camera, const double p[3],
                              int w, int h) {
  const double* pos = d->cam_xpos + 3 * camera;
  const double* mat = d->cam_xmat + 9 * camera;
  double rel[3] = {p[0] - pos[0], p[1] - pos[1], p[2] - pos[2]};
  double local[3];
  mju_mulMatTVec(local, mat, rel, 3, 3);  // camera frame: x right, y up, looking along -z
  const double f = 0.5 * h / std::tan(m->cam_fovy[camera] * M_PI / 360.0);
  return {0.5 * w + f * local[0] / -local[2], 0.5 * h - f * local[1] / -local[2]};
}

TEST_F(CabinetRender, SceneCameraRgbShowsTheBrownCabinet) {
  Renderer renderer(scene_->model(), 640, 480);
  RgbImage rgb = renderer.RenderRgb(data_, scene_->scene_camera());
  ASSERT_EQ(rgb.width, 640);
  ASSERT_EQ(rgb.height, 480);
  int brown = 0, distinct_rows = 0;
  for (int y = 0; y < rgb.height; ++y) {
    for (int x = 0; x < rgb.width; ++x) {
      const uint8_t* p = rgb.At(x, y);
      // Lit wood (0.55 0.35 0.18): red clearly above green above blue.
      if (p[0] > 60 && p[0] > p[1] + 25 && p[1] > p[2] + 15) ++brown;
    }
    if (std::memcmp(rgb.At(0, y), rgb.At(0, 0), rgb.width * 3) != 0) ++distinct_rows;
  }
  EXPECT_GT(distinct_rows, 100) << "image looks blank";
  EXPECT_GT(brown, 640 * 480 / 50) << "less than 2 % of the image is cabinet brown";
}

TEST(Renderer, DepthIsInMetres) {
  TempDir dir;
  mjModel* m = LoadXmlString(kPlaneModel, dir);
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  {
    Renderer renderer(m, 320, 240);
    DepthImage depth = renderer.RenderDepth(d, "down");
    // The camera looks down from 1.5 m; depth is along the optical axis, so the plane reads 1.5
    // everywhere and the box top (0.2 m high) reads 1.3.
    EXPECT_NEAR(depth.At(160, 120), 1.5, 1.5 * 0.02);
    EXPECT_NEAR(depth.At(5, 5), 1.5, 1.5 * 0.02);
    double box_top[3] = {0.3, 0.1, 0.2};
    auto uv = Project(m, d, 0, box_top, 320, 240);
    EXPECT_NEAR(depth.At(static_cast<int>(uv[0]), static_cast<int>(uv[1])), 1.3, 1.3 * 0.02);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST_F(CabinetRender, SegmentationNamesTheCatalogueObjects) {
  Renderer renderer(scene_->model(), 640, 480);
  SegmentationImage seg =
      renderer.RenderSegmentation(data_, scene_->scene_camera(), scene_->BodyObjectNames());
  EXPECT_TRUE(seg.Contains("wooden_cabinet", 1000));
  EXPECT_TRUE(seg.Contains("yellow_cube", 20));
  EXPECT_TRUE(seg.Contains("red_block", 20));
  // The ids map to the right geoms: the cube's centre pixel is labelled as the cube.
  const SceneObject* cube = scene_->FindObject("yellow_cube");
  ASSERT_NE(cube, nullptr);
  const int camera = mj_name2id(scene_->model(), mjOBJ_CAMERA, scene_->scene_camera().c_str());
  auto uv = Project(scene_->model(), data_, camera, data_->xpos + 3 * cube->body_id, 640, 480);
  const int label = seg.At(static_cast<int>(uv[0]), static_cast<int>(uv[1]));
  ASSERT_GE(label, 0);
  EXPECT_EQ(seg.objects[label].name, "yellow_cube");
}

TEST_F(CabinetRender, RendersFromAnotherThreadAndWithTwoRenderers) {
  Renderer first(scene_->model(), 320, 240);
  Renderer second(scene_->model(), 160, 120);
  RgbImage a = first.RenderRgb(data_, "scene");
  RgbImage b;
  std::thread worker([&] { b = second.RenderRgb(data_, "scene"); });
  worker.join();
  RgbImage again;
  std::thread other([&] { again = first.RenderRgb(data_, "scene"); });
  other.join();
  EXPECT_EQ(b.width, 160);
  EXPECT_EQ(a.rgb, again.rgb);
}

TEST_F(CabinetRender, AnExplicitCameraAtTheModelCamerasPoseRendersTheSameImage) {
  Renderer renderer(scene_->model(), 320, 240);
  const RenderCamera camera = renderer.CameraOf(data_, scene_->scene_camera());
  EXPECT_EQ(camera.width, 320);
  const int id = mj_name2id(scene_->model(), mjOBJ_CAMERA, scene_->scene_camera().c_str());
  EXPECT_EQ(camera.fovy_deg, scene_->model()->cam_fovy[id]);
  RgbImage named_rgb, pose_rgb;
  DepthImage named_depth, pose_depth;
  renderer.RenderRgbDepth(data_, scene_->scene_camera(), &named_rgb, &named_depth);
  renderer.RenderRgbDepth(data_, camera, &pose_rgb, &pose_depth);
  ASSERT_EQ(pose_rgb.rgb.size(), named_rgb.rgb.size());
  // The GL camera is set in float from the same numbers: at most a stray pixel may differ.
  size_t differ = 0;
  for (size_t i = 0; i < named_rgb.rgb.size(); ++i) differ += named_rgb.rgb[i] != pose_rgb.rgb[i];
  EXPECT_LE(differ, named_rgb.rgb.size() / 1000);
  double depth_error = 0;
  for (size_t i = 0; i < named_depth.depth_m.size(); ++i) {
    depth_error = std::max(depth_error,
                           std::abs(double(named_depth.depth_m[i]) - pose_depth.depth_m[i]));
  }
  EXPECT_LT(depth_error, 0.01);
  SegmentationImage seg =
      renderer.RenderSegmentation(data_, camera, scene_->BodyObjectNames());
  EXPECT_TRUE(seg.Contains("yellow_cube", 5));
}

TEST_F(CabinetRender, AnExplicitCameraRendersSmallerImagesAndMovesTheView) {
  Renderer renderer(scene_->model(), 320, 240);
  RenderCamera camera = renderer.CameraOf(data_, scene_->scene_camera());
  camera.width = 160;
  camera.height = 120;
  RgbImage small;
  DepthImage small_depth;
  renderer.RenderRgbDepth(data_, camera, &small, &small_depth);
  EXPECT_EQ(small.width, 160);
  EXPECT_EQ(small.height, 120);
  EXPECT_EQ(small_depth.width, 160);
  // The cube's centre lands where a 160 x 120 pinhole camera would put it.
  const SceneObject* cube = scene_->FindObject("yellow_cube");
  ASSERT_NE(cube, nullptr);
  const int id = mj_name2id(scene_->model(), mjOBJ_CAMERA, scene_->scene_camera().c_str());
  auto uv = Project(scene_->model(), data_, id, data_->xpos + 3 * cube->body_id, 160, 120);
  SegmentationImage seg = renderer.RenderSegmentation(data_, camera, scene_->BodyObjectNames());
  const int label = seg.At(static_cast<int>(uv[0]), static_cast<int>(uv[1]));
  ASSERT_GE(label, 0);
  EXPECT_EQ(seg.objects[label].name, "yellow_cube");
  // Moving the camera moves the picture.
  RenderCamera moved = camera;
  moved.pos[2] += 0.05;
  RgbImage shifted;
  renderer.RenderRgbDepth(data_, moved, &shifted, nullptr);
  EXPECT_NE(shifted.rgb, small.rgb);
  camera.width = 640;
  EXPECT_THROW(renderer.RenderRgbDepth(data_, camera, &small, nullptr), InputError);
}

TEST(Image, PngRoundTripKeepsEveryPixel) {
  TempDir dir;
  RgbImage image{7, 5, {}};
  for (int i = 0; i < 7 * 5 * 3; ++i) image.rgb.push_back(static_cast<uint8_t>(i * 37 % 256));
  const std::string path = dir.File("round.png");
  WritePng(path, image);
  RgbImage read = ReadPng(path);
  EXPECT_EQ(read.width, 7);
  EXPECT_EQ(read.height, 5);
  EXPECT_EQ(read.rgb, image.rgb);
  EXPECT_EQ(EncodePng(image).size(), fs::file_size(path));
}

TEST(Image, ReadingAMissingPngNamesThePath) {
  EXPECT_THAT([] { ReadPng("/nonexistent/x.png"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("/nonexistent/x.png")));
}

TEST(Renderer, UnknownCameraListsTheValidCameras) {
  TempDir dir;
  mjModel* m = LoadXmlString(kPlaneModel, dir);
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  {
    Renderer renderer(m, 64, 48);
    EXPECT_THAT(
        [&] { renderer.RenderRgb(d, "overhead"); },
        ::testing::ThrowsMessage<InputError>(::testing::AllOf(
            ::testing::HasSubstr("'overhead'"), ::testing::HasSubstr("valid cameras: down"))));
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(Renderer, SizeOverTheOffscreenBufferIsAnError) {
  TempDir dir;
  mjModel* m = LoadXmlString(kPlaneModel, dir);
  ASSERT_NE(m, nullptr);
  EXPECT_THAT([&] { Renderer renderer(m, 640, 480); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("320x240")));
  mj_deleteModel(m);
}

// Number of video frames ffprobe counts in `path`, or -1.
int CountFrames(const std::string& path) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 "
      "-show_entries stream=nb_read_frames -of csv=p=0 '" +
      path + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  int frames = -1;
  if (std::fscanf(pipe, "%d", &frames) != 1) frames = -1;
  pclose(pipe);
  return frames;
}

TEST(VideoWriter, WritesAPlayableMp4WithEveryFrame) {
  TempDir dir;
  const std::string path = dir.File("clip.mp4");
  {
    VideoWriter video(path, 64, 48, 10);
    for (int i = 0; i < 10; ++i) {
      RgbImage frame{64, 48, std::vector<uint8_t>(64 * 48 * 3, static_cast<uint8_t>(i * 25))};
      video.AddFrame(frame);
    }
    video.Close();
    EXPECT_EQ(video.frames(), 10);
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(CountFrames(path), 10);
}

TEST(VideoWriter, OddSizeIsAnError) {
  EXPECT_THROW(VideoWriter("/tmp/never.mp4", 65, 48, 10), InputError);
}

TEST(VideoWriter, AFailingFfmpegIsReportedNotHung) {
  // ffmpeg cannot create a file in a missing directory: it exits, and the writer reports it.
  auto record = [] {
    VideoWriter video("/nonexistent-dir/clip.mp4", 64, 48, 10);
    RgbImage frame{64, 48, std::vector<uint8_t>(64 * 48 * 3, 0)};
    for (int i = 0; i < 200; ++i) video.AddFrame(frame);
    video.Close();
  };
  EXPECT_THROW(record(), std::runtime_error);
}

}  // namespace
}  // namespace replan
