// Instructions in other words than the benchmark's become the same grounded goals.
#include "replan/reasoner/goal_parser.h"

#include <gtest/gtest.h>

#include "replan/common/error.h"
#include "reasoner_fixture.h"

namespace replan::reasoner {
namespace {

using testing::Kb;
using testing::ObjectsOf;

std::string GoalText(const std::string& instruction, const std::vector<ObjectEntry>& objects) {
  Catalogue catalogue(objects, Kb());
  return GoalParser(catalogue).Parse(instruction).Text();
}

TEST(GoalParser, CabinetInstructionsInManyWordings) {
  const auto objects = ObjectsOf("t3");
  EXPECT_EQ(GoalText("Open the wooden cabinet.", objects), "open(wooden_cabinet)");
  EXPECT_EQ(GoalText("Please open the cupboard", objects), "open(wooden_cabinet)");
  EXPECT_EQ(GoalText("Open the left door", objects), "open(wooden_cabinet_left_door)");
  EXPECT_EQ(GoalText("Place the yellow cube inside the wooden cabinet.", objects),
            "inside(yellow_cube, wooden_cabinet)");
  EXPECT_EQ(GoalText("put the cube into the cabinet", objects),
            "inside(yellow_cube, wooden_cabinet)");
  EXPECT_EQ(GoalText("Move the red block away from the cabinet", objects),
            "away(red_block, wooden_cabinet)");
  EXPECT_EQ(GoalText("close the right door", objects), "not open(wooden_cabinet_right_door)");
}

TEST(GoalParser, RelativeColourReferences) {
  auto objects = ObjectsOf("t6");
  testing::SetColour(objects, "crate", "yellow");
  EXPECT_EQ(GoalText("Place the cube with the same colour as the crate on the crate.", objects),
            "on(yellow_cube, crate)");
  EXPECT_EQ(GoalText("Put the cube whose colour differs from the crate on the crate", objects),
            "on(red_cube, crate)");
  EXPECT_EQ(GoalText("put the cube that is not red on top of the crate", objects),
            "on(yellow_cube, crate)");
  testing::SetColour(objects, "crate", "red");
  EXPECT_EQ(GoalText("Place the cube with the same color as the crate on the crate", objects),
            "on(red_cube, crate)");
  EXPECT_EQ(GoalText("take the red cube out of the crate", objects), "not inside(red_cube, crate)");
}

TEST(GoalParser, ScenesWithSeveralContainers) {
  const auto long_horizon = ObjectsOf("t8");
  EXPECT_EQ(GoalText("Open the slide cabinet.", long_horizon), "open(slide_cabinet)");
  EXPECT_EQ(GoalText("open the brown cabinet", long_horizon), "open(hinge_cabinet)");
  EXPECT_EQ(GoalText("Find the weight", long_horizon), "visible(weight)");
  EXPECT_EQ(GoalText("put the weight on the sensor pad", long_horizon), "on(weight, green_sensor_pad)");
  const auto kitchen = ObjectsOf("t4");
  EXPECT_EQ(GoalText("Open the microwave.", kitchen), "open(microwave)");
  EXPECT_EQ(GoalText("put the apple in the small cabinet", kitchen), "inside(green_apple, hinge_cabinet)");
  const auto lever = ObjectsOf("t5");
  EXPECT_EQ(GoalText("Find the blue cube.", lever), "visible(blue_cube)");
  EXPECT_EQ(GoalText("pull the red lever", lever), "actuated(red_lever)");
}

TEST(GoalParser, SizeWordsAreSettledByPerceivedSizes) {
  const auto objects = ObjectsOf("t8");
  Catalogue catalogue(objects, Kb());
  GoalParser parser(catalogue);
  const Sizes sizes = {{"hinge_cabinet", 0.62}, {"slide_cabinet", 0.81}, {"microwave", 0.50}};
  EXPECT_EQ(parser.Parse("Open the small cabinet", &sizes).Text(), "open(hinge_cabinet)");
  EXPECT_EQ(parser.Parse("open the biggest cabinet", &sizes).Text(), "open(slide_cabinet)");
  // Without eyes, or when the sizes hardly differ, it stays ambiguous.
  EXPECT_THROW(parser.Parse("Open the small cabinet"), InputError);
  const Sizes close = {{"hinge_cabinet", 0.62}, {"slide_cabinet", 0.64}};
  EXPECT_THROW(parser.Parse("Open the small cabinet", &close), InputError);
}

TEST(GoalParser, UnreadableInstructionsSayWhatIsNotUnderstood) {
  const auto objects = ObjectsOf("t3");
  Catalogue catalogue(objects, Kb());
  GoalParser parser(catalogue);
  try {
    parser.Parse("Open the purple fridge");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("purple"), std::string::npos) << message;
    EXPECT_NE(message.find("wooden_cabinet"), std::string::npos) << message;
  }
  try {
    parser.Parse("Dance with the yellow cube");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("verbs"), std::string::npos) << e.what();
  }
  // Two cubes of the same category and no colour to tell them apart.
  const auto crate = ObjectsOf("t6");
  Catalogue crate_catalogue(crate, Kb());
  EXPECT_THROW(GoalParser(crate_catalogue).Parse("put the cube on the crate"), InputError);
}

}  // namespace
}  // namespace replan::reasoner
