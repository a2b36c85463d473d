// The symbolic planner on states as perception would report them.
#include "replan/reasoner/planner.h"

#include <gtest/gtest.h>

#include "reasoner_fixture.h"
#include "replan/reasoner/offline_roles.h"

namespace replan::reasoner {
namespace {

using testing::Kb;
using testing::ObjectsOf;

struct PlannerFixture {
  explicit PlannerFixture(const std::string& task) : PlannerFixture(ObjectsOf(task)) {}
  explicit PlannerFixture(std::vector<ObjectEntry> objects)
      : catalogue(std::move(objects), Kb()), parser(catalogue), planner(catalogue, parser) {}
  std::vector<std::string> Plan(const std::string& goal, const Knowledge& k) const {
    FactSet state = planner.StateFrom(k);
    std::vector<std::string> out;
    for (const Step& s : planner.Search(state, planner.GoalOf(goal))) {
      out.push_back(planner.Write(s, state));
      state = planner.Apply(s, state);
    }
    return out;
  }
  Catalogue catalogue;
  GoalParser parser;
  SymbolicPlanner planner;
};

Knowledge Seen(std::vector<std::string> objects, std::vector<std::string> facts) {
  Knowledge k;
  k.seen_objects = std::move(objects);
  k.scene_facts = std::move(facts);
  return k;
}

TEST(SymbolicPlanner, OpensAClosedContainerBeforePuttingSomethingIn) {
  PlannerFixture f("t2");
  Knowledge k = Seen({"wooden_cabinet", "yellow_cube", "red_block"},
                     {"closed(wooden_cabinet_right_door)", "closed(wooden_cabinet_left_door)"});
  EXPECT_EQ(f.Plan("Place the yellow cube inside the wooden cabinet.", k),
            (std::vector<std::string>{"open wooden_cabinet_right_door",
                                      "put yellow_cube inside wooden_cabinet, keeping "
                                      "wooden_cabinet_right_door open"}));
  // Already open: straight in.
  k.scene_facts = {"open(wooden_cabinet_left_door)"};
  EXPECT_EQ(f.Plan("Place the yellow cube inside the wooden cabinet.", k),
            (std::vector<std::string>{"put yellow_cube inside wooden_cabinet, keeping "
                                      "wooden_cabinet_left_door open"}));
}

TEST(SymbolicPlanner, ABlockerNamedByADiagnosisIsMovedFirst) {
  PlannerFixture f("t3");
  Knowledge k = Seen({"wooden_cabinet", "yellow_cube", "red_block"}, {"extent(red_block, 0.40)"});
  k.attempts.push_back({"open wooden_cabinet_right_door", 0, false, "timeout", ""});
  Diagnosis d;
  d.subtask = "open wooden_cabinet_right_door";
  d.after_attempts = 1;
  PerceiverAnswer a;
  a.facts = {"blocks(red_block, wooden_cabinet_right_door)", "extent(red_block, 0.40)"};
  d.answers.push_back(a);
  k.diagnoses.push_back(d);
  EXPECT_EQ(f.Plan("open wooden_cabinet_right_door", k),
            (std::vector<std::string>{
                "move red_block away from wooden_cabinet_right_door, at least 0.45 m away",
                "open wooden_cabinet_right_door"}));
}

TEST(SymbolicPlanner, ALockedDoorIsOpenedAfterTheLeverSeen) {
  PlannerFixture f("t5");
  // The blue cube is not seen: it is looked for in the only closed container.
  Knowledge k = Seen({"wooden_cabinet", "red_lever"}, {"range(wooden_cabinet, 0.80)"});
  EXPECT_EQ(f.Plan("Find the blue cube.", k),
            (std::vector<std::string>{"open wooden_cabinet_right_door"}));
  k.attempts.push_back({"open wooden_cabinet_right_door", 0, false, "timeout", ""});
  Diagnosis d;
  d.subtask = "open wooden_cabinet_right_door";
  d.after_attempts = 1;
  PerceiverAnswer nothing, state, unlockers;
  nothing.facts = {"nothing_blocks(wooden_cabinet_right_door)"};
  state.facts = {"closed(wooden_cabinet_right_door)"};
  unlockers.facts = {"actuator(red_lever)"};
  d.answers = {nothing, state, unlockers};
  k.diagnoses.push_back(d);
  EXPECT_EQ(f.Plan("open wooden_cabinet_right_door", k),
            (std::vector<std::string>{"pull red_lever", "open wooden_cabinet_right_door"}));
}

TEST(SymbolicPlanner, AnObjectNotFoundBehindOneDoorIsLookedForBehindTheNext) {
  PlannerFixture f("t5");
  Knowledge k = Seen({"wooden_cabinet", "red_lever"}, {"range(wooden_cabinet, 0.80)"});
  k.attempts.push_back({"open wooden_cabinet_right_door", 0, true, "converged", ""});
  Diagnosis d;
  d.subtask = "Find the blue cube.";
  d.after_attempts = 1;
  PerceiverAnswer where;
  where.facts = {"hidden(blue_cube)"};
  d.answers = {where};
  k.diagnoses.push_back(d);
  EXPECT_EQ(f.Plan("Find the blue cube.", k),
            (std::vector<std::string>{"open wooden_cabinet_left_door"}));
}

TEST(SymbolicPlanner, AHeavyObjectHiddenInACabinetIsFetchedForASensor) {
  PlannerFixture f("t8");
  Knowledge k = Seen({"slide_cabinet", "hinge_cabinet", "green_sensor_pad", "microwave"},
                     {"range(hinge_cabinet, 0.71)", "range(slide_cabinet, 0.79)",
                      "range(microwave, 0.80)", "pressure_sensor(green_sensor_pad)"});
  k.attempts.push_back({"open slide_cabinet_door", 0, false, "timeout", ""});
  Diagnosis d;
  d.subtask = "open slide_cabinet_door";
  d.after_attempts = 1;
  PerceiverAnswer nothing, unlockers;
  nothing.facts = {"nothing_blocks(slide_cabinet_door)"};
  unlockers.facts = {"pressure_sensor(green_sensor_pad)"};
  d.answers = {nothing, unlockers};
  k.diagnoses.push_back(d);
  EXPECT_EQ(f.Plan("open slide_cabinet_door", k),
            (std::vector<std::string>{
                "open hinge_cabinet_door",
                "put weight on green_sensor_pad, keeping hinge_cabinet_door open",
                "open slide_cabinet_door"}));
}

TEST(SymbolicPlanner, AFullContainerIsEmptiedFirst) {
  auto objects = ObjectsOf("t7");
  testing::SetColour(objects, "crate", "red");
  PlannerFixture f(objects);
  // The crate's description says it has room for one cube.
  Knowledge k = Seen({"crate", "red_cube", "yellow_cube"},
                     {"inside(yellow_cube, crate)", "extent(crate, 0.12)"});
  EXPECT_EQ(f.Plan("Place the cube with the same colour as the crate on the crate.", k),
            (std::vector<std::string>{"take yellow_cube out of crate, at least 0.27 m away",
                                      "put red_cube on crate"}));
}

TEST(SymbolicPlanner, WithoutPerceptionWhatIsToBeFoundIsLookedFor) {
  // The object list only (the no-perceiver ablation, or no-replan's first plan): nothing is
  // known to be in sight, so finding the cube opens the nearest closed container.
  PlannerFixture f("t5");
  EXPECT_EQ(f.Plan("Find the blue cube.", Knowledge{}),
            (std::vector<std::string>{"open wooden_cabinet_right_door"}));
  PlannerFixture cabinet("t2");
  const auto plan = cabinet.Plan("Place the yellow cube inside the wooden cabinet.", Knowledge{});
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0], "open wooden_cabinet_right_door");
}

TEST(SymbolicPlanner, SubtasksReadBackWithTheirClauses) {
  PlannerFixture f("t8");
  auto step = f.planner.Read("put weight on green_sensor_pad, keeping hinge_cabinet_door open");
  ASSERT_TRUE(step);
  EXPECT_EQ(step->op->name, "press");
  EXPECT_EQ(step->holds, std::vector<std::string>{"hinge_cabinet_door"});
  EXPECT_FALSE(f.planner.Read("dance with the weight"));
  EXPECT_FALSE(f.planner.Read("open green_sensor_pad"));  // not a door
}

TEST(OfflineTranslator, FillsTheOperatorsTemplateWithTheSceneParts) {
  Reasoner reasoner(ObjectsOf("t8"), Kb());
  std::string why;
  EXPECT_EQ(reasoner.Program("put weight on green_sensor_pad, keeping hinge_cabinet_door open", &why),
            "reset_reward()\n"
            "minimize_l2_distance_reward(\"palm\", \"weight\")\n"
            "set_joint_fraction_reward(\"hinge_cabinet_door\", 1)\n"
            "minimize_l2_distance_reward(\"weight\", \"green_sensor_pad_top\")\n"
            "stack_reward(\"weight\", \"green_sensor_pad\", primary_reward=True)\n"
            "execute_plan()\n");
  // A support without a top part: only the stacking term carries the object.
  Reasoner kitchen(ObjectsOf("t4"), Kb());
  const std::string on_counter = kitchen.Program("put the apple on the counter", &why);
  EXPECT_EQ(on_counter.find("\"counter\")\n"), std::string::npos) << on_counter;
  EXPECT_NE(on_counter.find("stack_reward(\"green_apple\", \"counter\", primary_reward=True)"),
            std::string::npos)
      << on_counter << why;
  // Words, not an operator's phrasing: read as a goal and translated as the step achieving it.
  Reasoner cabinet(ObjectsOf("t3"), Kb());
  EXPECT_NE(cabinet.Program("Open the right door of the cupboard", &why)
                .find("set_joint_fraction_reward(\"wooden_cabinet_right_door\", 1, primary_reward=True)"),
            std::string::npos)
      << why;
  EXPECT_EQ(cabinet.Program("Find the yellow cube", &why), "");
  EXPECT_NE(why.find("visible(yellow_cube)"), std::string::npos) << why;
}

}  // namespace
}  // namespace replan::reasoner
