// Numbers of a scene's MJCF outside their ranges (a zero timestep, a NaN position, an absurd
// size) are errors naming the model file, the line, the element and the range.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "replan/common/error.h"
#include "replan/sim/scene.h"

namespace replan {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string LoadError(const std::string& package) {
  try {
    Scene::Load(REPLAN_SOURCE_DIR "/tests/sim/data/" + package);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneNumbers, ZeroTimestepIsAnError) {
  EXPECT_THAT(LoadError("zero_timestep"),
              AllOf(HasSubstr("tests/sim/data/zero_timestep/scene.xml:2: "),
                    HasSubstr("option timestep 0 is outside [1e-05, 0.1] s")));
}

TEST(SceneNumbers, NanPositionIsAnError) {
  EXPECT_THAT(LoadError("nan_position"),
              AllOf(HasSubstr("tests/sim/data/nan_position/scene.xml:5: "),
                    HasSubstr("body 'box': pos"), HasSubstr("[-1000, 1000] m")));
}

TEST(SceneNumbers, AbsurdSizeIsAnError) {
  EXPECT_THAT(LoadError("huge_size"),
              AllOf(HasSubstr("tests/sim/data/huge_size/scene.xml:7: "),
                    HasSubstr("geom 'slab': size 1e+300 is outside [0, 1000] m")));
}

}  // namespace
}  // namespace replan
