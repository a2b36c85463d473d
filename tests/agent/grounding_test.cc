// Grounding the names a model writes to the catalogue names of the real scenes.
#include "replan/agent/grounding.h"

#include <gtest/gtest.h>

#include "replan/agent/world_executor.h"
#include "replan/bench/task.h"
#include "replan/control/cost.h"

namespace replan {
namespace {

std::vector<ObjectEntry> ObjectsOf(const std::string& task_id) {
  return WorldExecutor(LoadTask(task_id), 0).Objects();
}

std::string Ground(const std::string& phrase, const std::vector<ObjectEntry>& objects) {
  return GroundName(phrase, objects).value_or("<none>");
}

TEST(GroundName, CabinetSceneWordsMeanItsObjectsPartsAndJoints) {
  const auto objects = ObjectsOf("t3");
  EXPECT_EQ(Ground("red bar", objects), "red_block");
  EXPECT_EQ(Ground("the red block", objects), "red_block");
  EXPECT_EQ(Ground("the yellow box", objects), "yellow_cube");
  EXPECT_EQ(Ground("Cube", objects), "yellow_cube");
  EXPECT_EQ(Ground("the cupboard", objects), "wooden_cabinet");
  EXPECT_EQ(Ground("the cabinet's right handle", objects), "wooden_cabinet_right_handle");
  EXPECT_EQ(Ground("right door", objects), "wooden_cabinet_right_door");
  EXPECT_EQ(Ground("inside of the cabinet", objects), "wooden_cabinet_inside");
  EXPECT_EQ(Ground("the gripper", objects), "palm");
}

TEST(GroundName, AmbiguousOrAbsentThingsAreNotGrounded) {
  const auto objects = ObjectsOf("t3");
  EXPECT_EQ(Ground("cabinet handle", objects), "<none>");  // left or right
  EXPECT_EQ(Ground("green ball", objects), "<none>");
  EXPECT_EQ(Ground("blue cube", objects), "<none>");  // the only cube is yellow
  EXPECT_EQ(Ground("", objects), "<none>");
  EXPECT_EQ(Ground("the", objects), "<none>");
  // A typo goes back to the model with the parser's suggestions instead.
  EXPECT_EQ(Ground("wooden_cabinet_handel", objects), "<none>");
  EXPECT_EQ(Ground("red bar near the door", objects), "<none>");
}

TEST(GroundName, KitchenAndLeverScenes) {
  const auto kitchen = ObjectsOf("t4");
  EXPECT_EQ(Ground("the kettle", kitchen), "blue_kettle");
  EXPECT_EQ(Ground("kettle handle", kitchen), "blue_kettle_handle");
  EXPECT_EQ(Ground("microwave handle", kitchen), "microwave_handle");
  EXPECT_EQ(Ground("the oven door", kitchen), "microwave_door");
  EXPECT_EQ(Ground("apple", kitchen), "green_apple");
  // The lever cabinet has a red lever but no red bar.
  const auto lever = ObjectsOf("t5");
  EXPECT_EQ(Ground("red bar", lever), "<none>");
  EXPECT_EQ(Ground("the red switch", lever), "red_lever");
  EXPECT_EQ(Ground("lever knob", lever), "red_lever_handle");
}

// A vision model often adds where a thing is or how it looks to its name; the name still counts.
TEST(GroundSeenName, ANoteOnWhereAThingIsOrHowItLooksDoesNotHideItsName) {
  auto Ground = [](const std::string& phrase, const std::vector<ObjectEntry>& objects) {
    return GroundSeenName(phrase, objects).value_or("<none>");
  };
  const auto kitchen = ObjectsOf("t4");
  EXPECT_EQ(Ground("green apple inside the microwave", kitchen), "green_apple");
  EXPECT_EQ(Ground("blue kettle (mostly hidden behind the open microwave door)", kitchen),
            "blue_kettle");
  EXPECT_EQ(Ground("silver microwave with its door wide open", kitchen), "microwave");
  EXPECT_EQ(Ground("blue kettle, lying on its side", kitchen), "blue_kettle");
  const auto cabinet = ObjectsOf("t3");
  EXPECT_EQ(Ground("red bar lying across both door handles", cabinet), "red_block");
  // The note is dropped only when the whole phrase names nothing: a part named with its
  // object's words keeps them, and a head that is itself ambiguous still grounds to nothing.
  EXPECT_EQ(Ground("inside of the cabinet", cabinet), "wooden_cabinet_inside");
  EXPECT_EQ(Ground("handle on the cabinet door", cabinet), "<none>");
  EXPECT_EQ(Ground("green ball on the floor", cabinet), "<none>");
  // In a program the same words mean a place, and are not grounded to the object.
  EXPECT_EQ(GroundName("red bar lying across both door handles", cabinet), std::nullopt);
}

TEST(GroundProgramNames, SubstitutesOnlyUnknownLiteralsThatGround) {
  const auto objects = ObjectsOf("t3");
  const ProgramNames names = NamesOf(*LoadTask("t3").scene);
  std::vector<std::string> valid = names.points;
  valid.insert(valid.end(), names.articulations.begin(), names.articulations.end());
  const std::string program =
      "# move the 'red bar' away\n"
      "minimize_l2_distance_reward(\"palm\", 'red bar')\n"
      "maximize_l2_distance_reward(\"red_block\", \"green ball\", primary_reward=True)\n";
  GroundedProgram g = GroundProgramNames(program, objects, valid);
  EXPECT_EQ(g.text,
            "# move the 'red bar' away\n"
            "minimize_l2_distance_reward(\"palm\", 'red_block')\n"
            "maximize_l2_distance_reward(\"red_block\", \"green ball\", primary_reward=True)\n");
  ASSERT_EQ(g.names.size(), 1u);
  EXPECT_EQ(g.names.at("red bar"), "red_block");
  // The ungrounded name is still reported by the parser, with its suggestions.
  ParseResult parsed = ParseRewardProgram(g.text, names);
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(FormatProgramErrors(parsed.errors()).find("green ball"), std::string::npos);
}

TEST(GroundProgramNames, UnterminatedLiteralIsLeftForTheParser) {
  const auto objects = ObjectsOf("t3");
  GroundedProgram g = GroundProgramNames("minimize_l2_distance_reward(\"palm\", \"red bar",
                                         objects, {"palm"});
  EXPECT_EQ(g.text, "minimize_l2_distance_reward(\"palm\", \"red bar");
  EXPECT_TRUE(g.names.empty());
}

}  // namespace
}  // namespace replan
