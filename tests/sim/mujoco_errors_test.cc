// MuJoCo's errors become exceptions (its default handler waits for Enter on stdin and exits):
// thrown from inside MuJoCo's C code, caught in C++, naming what was being loaded or rendered.
#include "replan/sim/mujoco_errors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>

#include "replan/sim/renderer.h"
#include "replan/sim/scene.h"

namespace replan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(MujocoErrors, AnErrorInsideMujocoThrowsThroughItsCode) {
  InstallMujocoErrorHandlers();
  std::string message;
  try {
    mju_malloc(SIZE_MAX / 2);  // mju_malloc calls mju_error when the allocation fails
  } catch (const MujocoError& e) {
    message = e.what();
  }
  EXPECT_THAT(message, HasSubstr("MuJoCo error: Could not allocate memory"));
  // MuJoCo works normally afterwards.
  void* p = mju_malloc(64);
  EXPECT_NE(p, nullptr);
  mju_free(p);
}

TEST(MujocoErrors, TheInnermostContextIsNamed) {
  std::string message;
  {
    MujocoErrorContext outer("outer.xml");
    MujocoErrorContext inner("scenes/x/scene.xml");
    try {
      mju_error("something broke");
    } catch (const MujocoError& e) {
      message = e.what();
    }
  }
  EXPECT_EQ(message, "scenes/x/scene.xml: MuJoCo error: something broke");
}

TEST(MujocoErrors, AnOffscreenBufferTooLargeForTheGpuIsAnErrorNotAPrompt) {
  auto scene = Scene::Load(REPLAN_SOURCE_DIR "/tests/sim/data/wide_offscreen");
  std::string message;
  try {
    Renderer renderer(scene->model(), 64, 48);
  } catch (const MujocoError& e) {
    message = e.what();
  }
  EXPECT_THAT(message, AllOf(HasSubstr("tests/sim/data/wide_offscreen/scene.xml: MuJoCo error:"),
                             HasSubstr("offscreen")));
  // Rendering still works for a sane model.
  auto cabinet = Scene::Load("cabinet");
  Renderer renderer(cabinet->model(), 64, 48);
  EXPECT_EQ(renderer.width(), 64);
}

}  // namespace
}  // namespace replan
