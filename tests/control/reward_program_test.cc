// The reward-program parser and validator: every accepted form, every error class with its
// message, line and column, and programs shaped like the ones models write.
#include "replan/control/reward_program.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace replan {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// The names of the wooden cabinet scene.
ProgramNames CabinetNames() {
  ProgramNames names;
  names.objects = {"wooden_cabinet", "yellow_cube", "red_block"};
  names.points = {"palm",
                  "wooden_cabinet",
                  "wooden_cabinet_right_handle",
                  "wooden_cabinet_left_handle",
                  "wooden_cabinet_inside",
                  "yellow_cube",
                  "red_block",
                  "red_block_right_side",
                  "red_block_left_side"};
  names.articulations = {"wooden_cabinet", "wooden_cabinet_right_door", "wooden_cabinet_left_door"};
  return names;
}

RewardProgram ParseOk(const std::string& text) {
  ParseResult result = ParseRewardProgram(text, CabinetNames());
  EXPECT_TRUE(result.ok()) << FormatProgramErrors(result.errors()) << "in:\n" << text;
  if (!result.ok()) return {};
  return std::move(result).TakeProgram();
}

std::vector<ProgramError> ParseErrors(const std::string& text) {
  ParseResult result = ParseRewardProgram(text, CabinetNames());
  EXPECT_FALSE(result.ok()) << "accepted:\n" << text;
  return result.errors();
}

// The single error of a program; fails the test when there is not exactly one.
ProgramError OnlyError(const std::string& text) {
  const std::vector<ProgramError> errors = ParseErrors(text);
  EXPECT_EQ(errors.size(), 1u) << FormatProgramErrors(errors);
  return errors.empty() ? ProgramError{0, 0, ""} : errors[0];
}

#define EXPECT_ERROR_AT(error, l, c) \
  do {                               \
    EXPECT_EQ((error).line, l);      \
    EXPECT_EQ((error).column, c);    \
  } while (0)

constexpr char kOpenDoor[] =
    "reset_reward()\n"
    "minimize_l2_distance_reward(\"palm\", \"wooden_cabinet_right_handle\")\n"
    "set_joint_fraction_reward(\"wooden_cabinet\", 1, primary_reward=True)\n"
    "execute_plan(duration=10)\n";

// ---------------------------------------------------------------- accepted forms

TEST(RewardProgramTest, OpenDoorProgramBecomesTwoTermsWithTheJointPrimary) {
  const RewardProgram program = ParseOk(kOpenDoor);
  ASSERT_EQ(program.terms.size(), 2u);
  const RewardTerm& reach = program.terms[0];
  EXPECT_EQ(reach.kind, TermKind::kMinimizeDistance);
  EXPECT_EQ(reach.a, "palm");
  EXPECT_EQ(reach.b, "wooden_cabinet_right_handle");
  EXPECT_FALSE(reach.primary);
  EXPECT_EQ(reach.line, 2);
  const RewardTerm& open = program.terms[1];
  EXPECT_EQ(open.kind, TermKind::kJointFraction);
  EXPECT_EQ(open.a, "wooden_cabinet");
  EXPECT_TRUE(open.b.empty());
  EXPECT_DOUBLE_EQ(open.value, 1.0);
  EXPECT_TRUE(open.has_value);
  EXPECT_TRUE(open.primary);
  EXPECT_EQ(open.line, 3);
  EXPECT_EQ(program.primary_index, 1);
  ASSERT_TRUE(program.duration_s.has_value());
  EXPECT_DOUBLE_EQ(*program.duration_s, 10.0);
  EXPECT_EQ(program.source, kOpenDoor);
}

TEST(RewardProgramTest, SingleAndDoubleQuotesAreTheSame) {
  const RewardProgram program =
      ParseOk("minimize_l2_distance_reward('palm', \"yellow_cube\", primary_reward=True)\n");
  ASSERT_EQ(program.terms.size(), 1u);
  EXPECT_EQ(program.terms[0].a, "palm");
  EXPECT_EQ(program.terms[0].b, "yellow_cube");
}

TEST(RewardProgramTest, KeywordAndPositionalArgumentsGiveTheSameTerm) {
  const RewardProgram positional =
      ParseOk("set_joint_fraction_reward('wooden_cabinet_left_door', 0.5, True)");
  const RewardProgram keywords = ParseOk(
      "set_joint_fraction_reward(primary_reward=True, fraction=0.5, "
      "joint='wooden_cabinet_left_door')");
  const RewardProgram mixed = ParseOk(
      "set_joint_fraction_reward('wooden_cabinet_left_door', fraction=0.5, "
      "primary_reward=True)");
  for (const RewardProgram* p : {&positional, &keywords, &mixed}) {
    ASSERT_EQ(p->terms.size(), 1u);
    EXPECT_EQ(p->terms[0].a, "wooden_cabinet_left_door");
    EXPECT_DOUBLE_EQ(p->terms[0].value, 0.5);
    EXPECT_TRUE(p->terms[0].primary);
  }
}

TEST(RewardProgramTest, BooleansMayBeCapitalisedOrNot) {
  const RewardProgram program = ParseOk(
      "minimize_l2_distance_reward('palm', 'yellow_cube', primary_reward=false)\n"
      "minimize_l2_distance_reward('yellow_cube', 'wooden_cabinet_inside', primary_reward=true)\n"
      "set_gripper_reward(1, primary_reward=False)\n");
  ASSERT_EQ(program.terms.size(), 3u);
  EXPECT_EQ(program.primary_index, 1);
}

TEST(RewardProgramTest, NumbersMayBeIntegersDecimalsOrExponents) {
  const RewardProgram program = ParseOk(
      "set_joint_fraction_reward('wooden_cabinet', 1e0)\n"
      "lift('yellow_cube', 2.5e-1, primary_reward=True)\n"
      "maximize_l2_distance_reward('yellow_cube', 'palm', distance=.5)\n"
      "set_gripper_reward(0)\n"
      "execute_plan(duration=1.5E1)\n");
  ASSERT_EQ(program.terms.size(), 4u);
  EXPECT_DOUBLE_EQ(program.terms[0].value, 1.0);
  EXPECT_DOUBLE_EQ(program.terms[1].value, 0.25);
  EXPECT_DOUBLE_EQ(program.terms[2].value, 0.5);
  EXPECT_DOUBLE_EQ(program.terms[3].value, 0.0);
  EXPECT_DOUBLE_EQ(*program.duration_s, 15.0);
}

TEST(RewardProgramTest, NegativeNumbersAreReadAsNumbers) {
  // No argument takes a negative value, so the sign shows up in the range error.
  const ProgramError e = OnlyError("lift('yellow_cube', -0.1, primary_reward=True)");
  EXPECT_EQ(e.message, "height -0.1 is out of range for lift; expected a value in (0, 0.5] m");
  EXPECT_ERROR_AT(e, 1, 21);
}

TEST(RewardProgramTest, CommentsAndBlankLinesAreIgnored) {
  const RewardProgram program = ParseOk(
      "# Open the right door.\n"
      "\n"
      "reset_reward()  # start from nothing\n"
      "   \n"
      "minimize_l2_distance_reward('palm', 'wooden_cabinet_right_handle')  # reach\n"
      "set_joint_fraction_reward('wooden_cabinet', 1,  # fully open\n"
      "                          primary_reward=True)\n"
      "\n"
      "execute_plan()\n"
      "# done\n");
  ASSERT_EQ(program.terms.size(), 2u);
  EXPECT_EQ(program.terms[0].line, 5);
  EXPECT_EQ(program.terms[1].line, 6);
  EXPECT_FALSE(program.duration_s.has_value());
}

TEST(RewardProgramTest, FencedBlockIsTakenOutOfTheProse) {
  const std::string reply =
      "Sure. To open the door the gripper must reach the handle first:\n"
      "\n"
      "```python\n" +
      std::string(kOpenDoor) +
      "```\n"
      "The joint term is primary because the door being open means we are done.\n";
  const RewardProgram program = ParseOk(reply);
  ASSERT_EQ(program.terms.size(), 2u);
  // Lines count in the whole reply: the fence opens on line 3.
  EXPECT_EQ(program.terms[0].line, 5);
  EXPECT_EQ(program.source, reply);
}

TEST(RewardProgramTest, PlainFenceWithoutLanguageIsAccepted) {
  const RewardProgram program = ParseOk("Here:\n```\n" + std::string(kOpenDoor) + "```");
  EXPECT_EQ(program.terms.size(), 2u);
}

TEST(RewardProgramTest, ErrorPositionsInsideAFenceCountFromTheWholeReply) {
  const ProgramError e = OnlyError(
      "The plan:\n"
      "```python\n"
      "minimize_l2_distance_reward('palm', 'yellow_cub', primary_reward=True)\n"
      "```\n");
  EXPECT_ERROR_AT(e, 3, 37);
  EXPECT_THAT(e.message, StartsWith("unknown object or part 'yellow_cub'"));
}

TEST(RewardProgramTest, OnlyTheFirstFencedBlockIsRead) {
  const RewardProgram program = ParseOk(
      "```python\nlift('yellow_cube', 0.1, primary_reward=True)\n```\n"
      "Alternatively:\n```python\nnot even a program\n```\n");
  ASSERT_EQ(program.terms.size(), 1u);
  EXPECT_EQ(program.terms[0].kind, TermKind::kLift);
}

TEST(RewardProgramTest, UnclosedFenceRunsToTheEnd) {
  const RewardProgram program =
      ParseOk("```python\nlift('yellow_cube', 0.1, primary_reward=True)\nexecute_plan()\n");
  EXPECT_EQ(program.terms.size(), 1u);
}

TEST(RewardProgramTest, CallMaySpanLinesAndEndWithATrailingComma) {
  const RewardProgram program = ParseOk(
      "minimize_l2_distance_reward(\n"
      "    'yellow_cube',\n"
      "    'wooden_cabinet_inside',\n"
      "    primary_reward=True,\n"
      ")\n"
      "execute_plan(duration=20,)\n");
  ASSERT_EQ(program.terms.size(), 1u);
  EXPECT_EQ(program.terms[0].line, 1);
  EXPECT_TRUE(program.terms[0].primary);
  EXPECT_DOUBLE_EQ(*program.duration_s, 20.0);
}

TEST(RewardProgramTest, SemicolonsMayEndOrSeparateCalls) {
  const RewardProgram program = ParseOk(
      "reset_reward();\n"
      "minimize_l2_distance_reward('palm', 'yellow_cube'); set_gripper_reward(0, True);\n"
      "execute_plan();\n");
  ASSERT_EQ(program.terms.size(), 2u);
  EXPECT_EQ(program.primary_index, 1);
}

TEST(RewardProgramTest, SetPrimaryRewardMarksTheTermByIndex) {
  const RewardProgram program = ParseOk(
      "minimize_l2_distance_reward('palm', 'red_block_right_side')\n"
      "maximize_l2_distance_reward('red_block_right_side', 'wooden_cabinet_right_handle')\n"
      "set_primary_reward(1)\n"
      "execute_plan()\n");
  EXPECT_EQ(program.primary_index, 1);
  EXPECT_FALSE(program.terms[0].primary);
  EXPECT_TRUE(program.terms[1].primary);
}

TEST(RewardProgramTest, SetPrimaryRewardMayComeBeforeTheTermsItCounts) {
  const RewardProgram program = ParseOk(
      "set_primary_reward(index=0)\n"
      "lift('yellow_cube', 0.2)\n");
  EXPECT_EQ(program.primary_index, 0);
}

TEST(RewardProgramTest, SetPrimaryRewardAgreeingWithPrimaryArgumentIsOnePrimary) {
  const RewardProgram program = ParseOk(
      "lift('yellow_cube', 0.2, primary_reward=True)\n"
      "set_primary_reward(0)\n");
  EXPECT_EQ(program.primary_index, 0);
}

TEST(RewardProgramTest, MaximizeDistanceWithoutDistanceIsLeftUnset) {
  const RewardProgram program = ParseOk(
      "maximize_l2_distance_reward('yellow_cube', 'palm', primary_reward=True)\n"
      "maximize_l2_distance_reward('red_block', 'palm', distance=None)\n"
      "maximize_l2_distance_reward('red_block_left_side', 'palm', 0.4)\n");
  EXPECT_FALSE(program.terms[0].has_value);
  EXPECT_FALSE(program.terms[1].has_value);
  EXPECT_TRUE(program.terms[2].has_value);
  EXPECT_DOUBLE_EQ(program.terms[2].value, 0.4);
}

TEST(RewardProgramTest, ProgramWithoutResetOrExecutePlanIsAccepted) {
  const RewardProgram program = ParseOk("stack_reward('yellow_cube', 'red_block', True)");
  ASSERT_EQ(program.terms.size(), 1u);
  EXPECT_EQ(program.terms[0].kind, TermKind::kStack);
  EXPECT_EQ(program.terms[0].a, "yellow_cube");
  EXPECT_EQ(program.terms[0].b, "red_block");
  EXPECT_FALSE(program.duration_s.has_value());
}

TEST(RewardProgramTest, RangeBoundsFollowTheirBrackets) {
  // [0, 1] fraction, (0, 0.5] height, (0, 2] distance, (0, 120] duration: closed ends accepted.
  ParseOk(
      "set_joint_fraction_reward('wooden_cabinet', 0, True)\n"
      "lift('yellow_cube', 0.5)\n"
      "maximize_l2_distance_reward('yellow_cube', 'palm', 2)\n"
      "execute_plan(120)\n");
  EXPECT_THAT(OnlyError("lift('yellow_cube', 0, True)").message, HasSubstr("(0, 0.5] m"));
  EXPECT_THAT(OnlyError("maximize_l2_distance_reward('yellow_cube', 'palm', 0, True)").message,
              HasSubstr("(0, 2] m"));
  EXPECT_THAT(OnlyError("lift('yellow_cube', 0.1, True)\nexecute_plan(0)").message,
              HasSubstr("(0, 120] s"));
}

TEST(RewardProgramTest, TermFunctionNamesMatchTheProgramFunctions) {
  EXPECT_EQ(TermFunctionName(TermKind::kMinimizeDistance), "minimize_l2_distance_reward");
  EXPECT_EQ(TermFunctionName(TermKind::kMaximizeDistance), "maximize_l2_distance_reward");
  EXPECT_EQ(TermFunctionName(TermKind::kJointFraction), "set_joint_fraction_reward");
  EXPECT_EQ(TermFunctionName(TermKind::kLift), "lift");
  EXPECT_EQ(TermFunctionName(TermKind::kStack), "stack_reward");
  EXPECT_EQ(TermFunctionName(TermKind::kGripper), "set_gripper_reward");
}

// ---------------------------------------------------------------- programs shaped like a model's

TEST(RewardProgramTest, ModelProgramPushTheCubeAway) {
  const RewardProgram program = ParseOk(
      "```python\n"
      "reset_reward()\n"
      "minimize_l2_distance_reward(\"palm\", \"yellow_cube\")\n"
      "maximize_l2_distance_reward(\"yellow_cube\", \"wooden_cabinet\", distance=0.2, "
      "primary_reward=True)\n"
      "execute_plan(duration=15)\n"
      "```");
  EXPECT_EQ(program.primary_index, 1);
  EXPECT_EQ(program.terms[1].kind, TermKind::kMaximizeDistance);
  EXPECT_DOUBLE_EQ(program.terms[1].value, 0.2);
}

TEST(RewardProgramTest, ModelProgramPutTheCubeInsideTheCabinet) {
  const RewardProgram program = ParseOk(
      "I will grasp the cube and then move it inside.\n"
      "```python\n"
      "reset_reward()\n"
      "minimize_l2_distance_reward('palm', 'yellow_cube')\n"
      "set_gripper_reward(0)  # close on the cube\n"
      "minimize_l2_distance_reward('yellow_cube', 'wooden_cabinet_inside', primary_reward=True)\n"
      "execute_plan()\n"
      "```\n");
  ASSERT_EQ(program.terms.size(), 3u);
  EXPECT_EQ(program.terms[1].kind, TermKind::kGripper);
  EXPECT_EQ(program.primary_index, 2);
}

TEST(RewardProgramTest, ModelProgramLiftTheCube) {
  const RewardProgram program = ParseOk(
      "reset_reward()\n"
      "minimize_l2_distance_reward('palm', 'yellow_cube')\n"
      "set_gripper_reward(fraction=0)\n"
      "lift(obj='yellow_cube', height=0.15, primary_reward=True)\n"
      "execute_plan(duration=20)\n");
  EXPECT_EQ(program.terms[2].kind, TermKind::kLift);
  EXPECT_DOUBLE_EQ(program.terms[2].value, 0.15);
  EXPECT_EQ(program.primary_index, 2);
}

TEST(RewardProgramTest, ModelProgramRemoveTheBlockFromTheHandles) {
  const RewardProgram program = ParseOk(
      "reset_reward()\n"
      "minimize_l2_distance_reward(\"palm\", \"red_block_right_side\")\n"
      "maximize_l2_distance_reward(\"red_block_right_side\", \"wooden_cabinet_right_handle\",\n"
      "                            primary_reward=True)\n"
      "execute_plan()\n");
  EXPECT_EQ(program.primary_index, 1);
  EXPECT_FALSE(program.terms[1].has_value);
}

// ---------------------------------------------------------------- errors: names

TEST(RewardProgramTest, UnknownFunctionListsTheValidFunctionsClosestFirst) {
  const ProgramError e =
      OnlyError("reset_reward()\nminimise_l2_distance_reward('palm', 'yellow_cube', True)\n");
  EXPECT_ERROR_AT(e, 2, 1);
  EXPECT_THAT(e.message, StartsWith("unknown function 'minimise_l2_distance_reward'; valid "
                                    "functions (closest first): minimize_l2_distance_reward, "
                                    "maximize_l2_distance_reward, "));
  for (const std::string& name : RewardFunctionNames()) EXPECT_THAT(e.message, HasSubstr(name));
}

TEST(RewardProgramTest, UnknownPartListsTheThreeClosestNames) {
  const ProgramError e = OnlyError(
      "reset_reward()\n"
      "minimize_l2_distance_reward('palm', 'wooden_cabinet_right_handle')\n"
      "minimize_l2_distance_reward('palm', 'wooden_cabinet_handel', primary_reward=True)\n");
  EXPECT_ERROR_AT(e, 3, 37);
  EXPECT_EQ(e.message,
            "unknown part 'wooden_cabinet_handel'; closest valid names: "
            "wooden_cabinet_left_handle, wooden_cabinet_right_handle, wooden_cabinet_inside");
}

TEST(RewardProgramTest, UnknownObjectListsTheClosestObjects) {
  const ProgramError e = OnlyError("lift('green_cube', 0.1, primary_reward=True)");
  EXPECT_ERROR_AT(e, 1, 6);
  EXPECT_EQ(e.message,
            "unknown object 'green_cube'; closest valid names: yellow_cube, red_block, "
            "wooden_cabinet");
}

TEST(RewardProgramTest, PartWhereAnObjectIsExpectedSaysSo) {
  const ProgramError e = OnlyError("stack_reward('yellow_cube', 'red_block_left_side', True)");
  EXPECT_ERROR_AT(e, 1, 29);
  EXPECT_THAT(e.message, StartsWith("unknown object 'red_block_left_side' (it is a part or the "
                                    "gripper point; this argument takes a whole object); closest "
                                    "valid names: red_block"));
}

TEST(RewardProgramTest, UnknownJointListsTheClosestJoints) {
  const ProgramError e = OnlyError("set_joint_fraction_reward('wooden_cabinet_door', 1, True)");
  EXPECT_ERROR_AT(e, 1, 27);
  EXPECT_THAT(e.message, StartsWith("unknown joint 'wooden_cabinet_door'; closest valid names: "));
  EXPECT_THAT(e.message, HasSubstr("wooden_cabinet_right_door"));
}

TEST(RewardProgramTest, MisspelledGripperPointSuggestsPalm) {
  const ProgramError e = OnlyError("minimize_l2_distance_reward('plam', 'yellow_cube', True)");
  EXPECT_THAT(e.message, StartsWith("unknown object or part 'plam'; closest valid names: palm"));
}

TEST(RewardProgramTest, SceneWithoutJointsSaysSoInsteadOfSuggesting) {
  ProgramNames names = CabinetNames();
  names.articulations.clear();
  const ParseResult result =
      ParseRewardProgram("set_joint_fraction_reward('wooden_cabinet', 1, True)", names);
  ASSERT_EQ(result.errors().size(), 1u);
  EXPECT_EQ(result.errors()[0].message,
            "unknown joint 'wooden_cabinet'; this scene has no valid names of this kind");
}

// ---------------------------------------------------------------- errors: arguments

TEST(RewardProgramTest, NumberWhereANameIsExpectedIsAWrongType) {
  const ProgramError e = OnlyError("minimize_l2_distance_reward('palm', 0.5, True)");
  EXPECT_ERROR_AT(e, 1, 37);
  EXPECT_EQ(e.message,
            "argument 'b' of minimize_l2_distance_reward must be a quoted point name (\"palm\", "
            "an object or a part), got the number 0.5");
}

TEST(RewardProgramTest, UnquotedNameIsAWrongTypeThatShowsTheQuotes) {
  const ProgramError e = OnlyError("minimize_l2_distance_reward(palm, 'yellow_cube', True)");
  EXPECT_ERROR_AT(e, 1, 29);
  EXPECT_THAT(e.message, HasSubstr("got the unquoted name palm (names need quotes: \"palm\")"));
}

TEST(RewardProgramTest, StringWhereANumberIsExpectedIsAWrongType) {
  const ProgramError e = OnlyError("set_joint_fraction_reward('wooden_cabinet', '1', True)");
  EXPECT_ERROR_AT(e, 1, 45);
  EXPECT_EQ(e.message,
            "argument 'fraction' of set_joint_fraction_reward must be a number in [0, 1], got the "
            "string \"1\"");
}

TEST(RewardProgramTest, NumberWhereABooleanIsExpectedIsAWrongType) {
  const ProgramError e = OnlyError("lift('yellow_cube', 0.1, primary_reward=1)");
  EXPECT_ERROR_AT(e, 1, 41);
  EXPECT_EQ(e.message, "argument 'primary_reward' of lift must be True or False, got the number 1");
}

TEST(RewardProgramTest, NoneForARequiredArgumentIsAWrongType) {
  const ProgramError e = OnlyError("lift('yellow_cube', None, True)");
  EXPECT_THAT(e.message, HasSubstr("must be a number in (0, 0.5] m, got None"));
}

TEST(RewardProgramTest, MissingRequiredArgumentShowsTheSignature) {
  const ProgramError e =
      OnlyError("set_joint_fraction_reward('wooden_cabinet', primary_reward=True)");
  EXPECT_ERROR_AT(e, 1, 1);
  EXPECT_EQ(e.message,
            "set_joint_fraction_reward is missing the required argument 'fraction' (a number in "
            "[0, 1]); call it as set_joint_fraction_reward(joint, fraction, "
            "primary_reward=False)");
}

TEST(RewardProgramTest, UnknownKeywordListsTheValidArguments) {
  const ProgramError e =
      OnlyError("minimize_l2_distance_reward('palm', 'yellow_cube', primary=True)");
  EXPECT_ERROR_AT(e, 1, 52);
  EXPECT_EQ(e.message,
            "unknown argument 'primary' for minimize_l2_distance_reward; valid arguments: a, b, "
            "primary_reward; call it as minimize_l2_distance_reward(a, b, primary_reward=False)");
}

TEST(RewardProgramTest, ArgumentGivenTwiceIsAnError) {
  const ProgramError e =
      OnlyError("lift('yellow_cube', 0.1, obj='red_block', primary_reward=True)");
  EXPECT_ERROR_AT(e, 1, 26);
  EXPECT_EQ(e.message, "argument 'obj' of lift is given more than once");
}

TEST(RewardProgramTest, TooManyPositionalArgumentsIsReportedOnce) {
  const ProgramError e = OnlyError("lift('yellow_cube', 0.1, True, 4, 5)");
  EXPECT_ERROR_AT(e, 1, 32);
  EXPECT_EQ(e.message,
            "lift takes at most 3 arguments, got 5; call it as lift(obj, height, "
            "primary_reward=False)");
}

TEST(RewardProgramTest, ArgumentsToResetRewardAreTooMany) {
  const std::vector<ProgramError> errors =
      ParseErrors("reset_reward('all')\nlift('yellow_cube', 0.1, True)");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].message,
            "reset_reward takes at most 0 arguments, got 1; call it as reset_reward()");
}

TEST(RewardProgramTest, PositionalArgumentAfterAKeywordIsAnError) {
  const std::vector<ProgramError> errors =
      ParseErrors("lift(obj='yellow_cube', 0.1, primary_reward=True)");
  ASSERT_GE(errors.size(), 1u);
  EXPECT_ERROR_AT(errors[0], 1, 25);
  EXPECT_THAT(errors[0].message, StartsWith("positional argument after a keyword argument"));
}

TEST(RewardProgramTest, OutOfRangeValueGivesTheRange) {
  const ProgramError e = OnlyError("set_joint_fraction_reward('wooden_cabinet', 1.5, True)");
  EXPECT_ERROR_AT(e, 1, 45);
  EXPECT_EQ(e.message,
            "fraction 1.5 is out of range for set_joint_fraction_reward; expected a value in "
            "[0, 1]");
  EXPECT_EQ(OnlyError("lift('yellow_cube', 0.8, True)").message,
            "height 0.8 is out of range for lift; expected a value in (0, 0.5] m");
  EXPECT_EQ(OnlyError("maximize_l2_distance_reward('yellow_cube', 'palm', 3, True)").message,
            "distance 3 is out of range for maximize_l2_distance_reward; expected a value in "
            "(0, 2] m");
  EXPECT_EQ(OnlyError("set_gripper_reward(2, True)").message,
            "fraction 2 is out of range for set_gripper_reward; expected a value in [0, 1]");
  EXPECT_EQ(OnlyError("set_gripper_reward(1, True)\nexecute_plan(duration=300)").message,
            "duration 300 is out of range for execute_plan; expected a value in (0, 120] s");
}

TEST(RewardProgramTest, PointComparedWithItselfIsAnError) {
  const ProgramError e = OnlyError("minimize_l2_distance_reward('palm', 'palm', True)");
  EXPECT_ERROR_AT(e, 1, 37);
  EXPECT_EQ(e.message,
            "minimize_l2_distance_reward compares 'palm' with itself; a and b must name two "
            "different points");
}

TEST(RewardProgramTest, ObjectStackedOnItselfIsAnError) {
  const ProgramError e = OnlyError("stack_reward('red_block', 'red_block', True)");
  EXPECT_THAT(e.message, HasSubstr("must name two different objects"));
}

// ---------------------------------------------------------------- errors: program structure

TEST(RewardProgramTest, NoPrimaryTermSaysHowToFixIt) {
  const ProgramError e = OnlyError(
      "reset_reward()\n"
      "minimize_l2_distance_reward('palm', 'wooden_cabinet_right_handle')\n"
      "set_joint_fraction_reward('wooden_cabinet', 1)\n"
      "execute_plan()\n");
  EXPECT_ERROR_AT(e, 2, 1);
  EXPECT_EQ(e.message,
            "no primary term; exactly one term must have primary_reward=True: the term whose "
            "completion means the subtask is done");
}

TEST(RewardProgramTest, SeveralPrimaryTermsAreListed) {
  const ProgramError e = OnlyError(
      "minimize_l2_distance_reward('palm', 'wooden_cabinet_right_handle', primary_reward=True)\n"
      "set_joint_fraction_reward('wooden_cabinet', 1, primary_reward=True)\n");
  EXPECT_ERROR_AT(e, 2, 63);
  EXPECT_EQ(e.message,
            "several primary terms: term 0 (minimize_l2_distance_reward, line 1), term 1 "
            "(set_joint_fraction_reward, line 2); exactly one term must have "
            "primary_reward=True, keep it on the term whose completion means the subtask is done");
}

TEST(RewardProgramTest, SetPrimaryRewardDisagreeingWithPrimaryArgumentIsSeveralPrimaries) {
  const ProgramError e = OnlyError(
      "lift('yellow_cube', 0.1, primary_reward=True)\n"
      "set_gripper_reward(0)\n"
      "set_primary_reward(1)\n");
  EXPECT_ERROR_AT(e, 3, 1);
  EXPECT_THAT(e.message, StartsWith("several primary terms: term 0 (lift, line 1), term 1 "
                                    "(set_gripper_reward, line 2)"));
}

TEST(RewardProgramTest, SetPrimaryRewardIndexMustNameATerm) {
  const ProgramError e = OnlyError(
      "minimize_l2_distance_reward('palm', 'yellow_cube')\n"
      "set_primary_reward(2)\n");
  EXPECT_ERROR_AT(e, 2, 1);
  EXPECT_EQ(e.message,
            "set_primary_reward(2): no such term; the program has 1 reward term, numbered 0 to 0 "
            "in order");
}

TEST(RewardProgramTest, SetPrimaryRewardIndexMustBeAnInteger) {
  const ProgramError e = OnlyError("lift('yellow_cube', 0.1)\nset_primary_reward(0.5)");
  EXPECT_ERROR_AT(e, 2, 20);
  EXPECT_EQ(e.message,
            "argument 'index' of set_primary_reward must be a term index (an integer, 0 for the "
            "first reward term), got the number 0.5");
}

TEST(RewardProgramTest, AnythingAfterExecutePlanIsAnError) {
  const ProgramError e = OnlyError(
      "lift('yellow_cube', 0.1, True)\n"
      "execute_plan()\n"
      "set_gripper_reward(1)\n"
      "execute_plan()\n");
  EXPECT_ERROR_AT(e, 3, 1);
  EXPECT_EQ(e.message,
            "nothing may follow execute_plan(); move set_gripper_reward before execute_plan() or "
            "remove it");
}

TEST(RewardProgramTest, ResetRewardIsAllowedOnlyFirst) {
  const ProgramError e = OnlyError("lift('yellow_cube', 0.1, True)\nreset_reward()\n");
  EXPECT_ERROR_AT(e, 2, 1);
  EXPECT_EQ(e.message,
            "reset_reward() is allowed only as the first call; move it to the top or remove it");
}

TEST(RewardProgramTest, ProgramWithoutTermsIsAnError) {
  const ProgramError e = OnlyError("```python\nreset_reward()\nexecute_plan()\n```");
  EXPECT_ERROR_AT(e, 2, 1);
  EXPECT_THAT(e.message, StartsWith("the program has no reward terms; add at least one"));
  EXPECT_THAT(OnlyError("").message, StartsWith("the program has no reward terms"));
}

// ---------------------------------------------------------------- errors: syntax

TEST(RewardProgramTest, AssignmentIsRejected) {
  const std::vector<ProgramError> errors = ParseErrors(
      "target = 'yellow_cube'\n"
      "minimize_l2_distance_reward('palm', 'yellow_cube', True)\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_ERROR_AT(errors[0], 1, 1);
  EXPECT_THAT(errors[0].message, StartsWith("assignments are not allowed"));
}

TEST(RewardProgramTest, ImportIsRejected) {
  const ProgramError e =
      OnlyError("from rewards import lift\nlift('yellow_cube', 0.1, primary_reward=True)\n");
  EXPECT_ERROR_AT(e, 1, 1);
  EXPECT_EQ(e.message, "imports are not allowed; the reward functions need no import");
}

// `from(` and `import(` start like a call but are refused before anything is read; recovery
// stopped right there and the parser looped forever, adding errors (found by fuzzing).
TEST(RewardProgramTest, ARefusedNameBeforeAParenthesisEndsWithAnError) {
  const std::vector<ProgramError> errors =
      ParseErrors("from('yellow_cube', 5.1)\nimport(x)\nlift('yellow_cube', 0.1, primary_reward=True)\n");
  ASSERT_EQ(errors.size(), 2u) << FormatProgramErrors(errors);
  EXPECT_EQ(errors[0].line, 1);
  EXPECT_EQ(errors[0].message, "imports are not allowed; the reward functions need no import");
  EXPECT_EQ(errors[1].line, 2);
  EXPECT_EQ(OnlyError("from(").message, "imports are not allowed; the reward functions need no import");
}

TEST(RewardProgramTest, ExpressionInAnArgumentIsRejected) {
  const ProgramError e = OnlyError("lift('yellow_cube', 0.1 + 0.1, True)");
  EXPECT_ERROR_AT(e, 1, 25);
  EXPECT_THAT(e.message, StartsWith("expressions are not allowed"));
}

TEST(RewardProgramTest, NestedCallIsRejected) {
  const ProgramError e = OnlyError("lift(get_object('cube'), 0.1, True)");
  EXPECT_ERROR_AT(e, 1, 6);
  EXPECT_THAT(e.message, StartsWith("nested calls are not allowed"));
}

TEST(RewardProgramTest, ModulePrefixIsRejected) {
  const ProgramError e = OnlyError("robot.lift('yellow_cube', 0.1, True)");
  EXPECT_EQ(e.message, "write the function name alone, without the prefix 'robot.'");
}

TEST(RewardProgramTest, ProseOutsideAFenceIsRejected) {
  const std::vector<ProgramError> errors =
      ParseErrors("Here is the plan.\nlift('yellow_cube', 0.1, True)\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_ERROR_AT(errors[0], 1, 1);
  EXPECT_THAT(errors[0].message, StartsWith("'Here' is not a reward call"));
}

TEST(RewardProgramTest, NumberWithAUnitIsRejected) {
  const ProgramError e = OnlyError("lift('yellow_cube', 0.1m, True)");
  EXPECT_ERROR_AT(e, 1, 21);
  EXPECT_THAT(e.message, StartsWith("'0.1m' is not a number; write plain numbers without units"));
}

TEST(RewardProgramTest, UnterminatedStringIsRejected) {
  const ProgramError e = OnlyError("lift('yellow_cube, 0.1, True)\nset_primary_reward(0)");
  EXPECT_ERROR_AT(e, 1, 6);
  EXPECT_EQ(e.message, "unterminated string; close it with ' on the same line");
}

TEST(RewardProgramTest, TypographicQuotesAreRejected) {
  const ProgramError e = OnlyError("lift(\xE2\x80\x9Cyellow_cube\xE2\x80\x9D, 0.1, True)");
  EXPECT_ERROR_AT(e, 1, 6);
  EXPECT_EQ(e.message,
            "unexpected character '\xE2\x80\x9C'; use only plain ASCII, with straight quotes \" "
            "or '");
}

TEST(RewardProgramTest, MissingClosingParenthesisIsFoundAndTheNextLineStillChecked) {
  const std::vector<ProgramError> errors = ParseErrors(
      "minimize_l2_distance_reward('palm', 'yellow_cube'\n"
      "lift('green_cube', 0.1, True)\n");
  ASSERT_EQ(errors.size(), 2u) << FormatProgramErrors(errors);
  EXPECT_ERROR_AT(errors[0], 1, 28);
  EXPECT_EQ(errors[0].message, "missing ')' to close the call to minimize_l2_distance_reward");
  EXPECT_ERROR_AT(errors[1], 2, 6);
  EXPECT_THAT(errors[1].message, StartsWith("unknown object 'green_cube'"));
}

TEST(RewardProgramTest, TwoCallsOnOneLineNeedASemicolon) {
  const ProgramError e = OnlyError(
      "minimize_l2_distance_reward('palm', 'yellow_cube') lift('yellow_cube', 0.1, True)");
  EXPECT_ERROR_AT(e, 1, 52);
  EXPECT_THAT(e.message, StartsWith("expected a new line or ';' after the call, found 'lift'"));
}

TEST(RewardProgramTest, MissingCommaBetweenArgumentsIsRejected) {
  const ProgramError e = OnlyError("lift('yellow_cube' 0.1, True)");
  EXPECT_ERROR_AT(e, 1, 20);
  EXPECT_EQ(e.message, "expected ',' or ')' after the argument, found '0.1'");
}

// ---------------------------------------------------------------- collecting and reporting

TEST(RewardProgramTest, EveryErrorIsCollectedInTextOrder) {
  const std::vector<ProgramError> errors = ParseErrors(
      "reset_reward()\n"
      "minimize_l2_distance_reward('palm', 'wooden_cabinet_handel')\n"
      "x = 3\n"
      "set_joint_fraction_reward('wooden_cabinet', 2, primary_reward=True)\n"
      "open_door()\n"
      "execute_plan(duration=10)\n");
  ASSERT_EQ(errors.size(), 4u) << FormatProgramErrors(errors);
  EXPECT_EQ(errors[0].line, 2);
  EXPECT_EQ(errors[1].line, 3);
  EXPECT_EQ(errors[2].line, 4);
  EXPECT_EQ(errors[3].line, 5);
}

TEST(RewardProgramTest, FormattedErrorsNameLineAndColumn) {
  const ParseResult result = ParseRewardProgram(
      "reset_reward()\n"
      "minimize_l2_distance_reward('palm', 'wooden_cabinet_handel')\n"
      "set_joint_fraction_reward('wooden_cabinet', 2, primary_reward=True)\n",
      CabinetNames());
  EXPECT_EQ(FormatProgramErrors(result.errors()),
            "line 2, column 37: unknown part 'wooden_cabinet_handel'; closest valid names: "
            "wooden_cabinet_left_handle, wooden_cabinet_right_handle, wooden_cabinet_inside\n"
            "line 3, column 45: fraction 2 is out of range for set_joint_fraction_reward; "
            "expected a value in [0, 1]\n");
}

TEST(RewardProgramTest, ProgramOfAFailedResultCannotBeUsed) {
  ParseResult result = ParseRewardProgram("lift('green_cube', 0.1, True)", CabinetNames());
  EXPECT_FALSE(result.ok());
  EXPECT_FALSE(static_cast<bool>(result));
  EXPECT_THROW(result.program(), std::logic_error);
  EXPECT_THROW(std::move(result).TakeProgram(), std::logic_error);
  EXPECT_THROW(ParseResult(std::vector<ProgramError>{}), std::invalid_argument);
}

TEST(RewardProgramTest, SuccessfulResultHasNoErrors) {
  const ParseResult result = ParseRewardProgram(kOpenDoor, CabinetNames());
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result.errors().empty());
  EXPECT_EQ(result.program().terms.size(), 2u);
}

TEST(RewardProgramTest, ApiDocumentDescribesEveryFunction) {
  std::ifstream in(std::string(REPLAN_SOURCE_DIR) + "/docs/reward-api.md");
  ASSERT_TRUE(in) << "docs/reward-api.md is missing";
  std::stringstream doc;
  doc << in.rdbuf();
  for (const std::string& name : RewardFunctionNames()) {
    EXPECT_THAT(doc.str(), HasSubstr("`" + name + "(")) << name << " is not documented";
  }
}

// The example kitchen docs/reward-api.md takes its names from (a scene of no benchmark task).
ProgramNames ExampleKitchenNames() {
  ProgramNames names;
  names.objects = {"white_fridge", "oak_dresser", "green_mug", "cardboard_box"};
  names.points = {"palm",          "white_fridge", "white_fridge_handle", "white_fridge_inside",
                  "oak_dresser",   "oak_dresser_top_handle", "green_mug", "cardboard_box"};
  names.articulations = {"white_fridge", "white_fridge_door", "oak_dresser",
                         "oak_dresser_top_drawer"};
  return names;
}

TEST(RewardProgramTest, EveryExampleInTheApiDocumentIsValid) {
  std::ifstream in(std::string(REPLAN_SOURCE_DIR) + "/docs/reward-api.md");
  ASSERT_TRUE(in) << "docs/reward-api.md is missing";
  std::string line, block;
  bool inside = false;
  int examples = 0;
  while (std::getline(in, line)) {
    if (!inside && line == "```python") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      ++examples;
      ParseResult result = ParseRewardProgram(block, ExampleKitchenNames());
      EXPECT_TRUE(result.ok()) << FormatProgramErrors(result.errors()) << "in:\n" << block;
    } else if (inside) {
      block += line + "\n";
    }
  }
  EXPECT_GE(examples, 5);
}

TEST(RewardProgramTest, WindowsLineEndingsAreAccepted) {
  const RewardProgram program = ParseOk(
      "```python\r\nreset_reward()\r\nlift('yellow_cube', 0.1, True)\r\nexecute_plan()\r\n```\r\n");
  ASSERT_EQ(program.terms.size(), 1u);
  EXPECT_EQ(program.terms[0].line, 3);
}

}  // namespace
}  // namespace replan
