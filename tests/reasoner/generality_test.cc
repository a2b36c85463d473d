// The offline roles on tasks of this folder's own (tests/reasoner/data), not the RC suite's:
// another door behind the lever's lock, an object to find inside a container a kettle keeps
// shut, a colour described by negation. Perception runs on the rendered scenes; a failed step
// is played by recording it as failed (no physics), and the diagnosis comes from the real
// perceiver looking at the scene.
#include <gtest/gtest.h>

#include "reasoner_fixture.h"
#include "replan/agent/trace.h"

namespace replan::reasoner {
namespace {

std::string DataTask(const std::string& name) {
  return std::string(REPLAN_SOURCE_DIR) + "/tests/reasoner/data/" + name + ".yaml";
}

struct Story {
  explicit Story(const std::string& task_name)
      : task(LoadTask(DataTask(task_name))),
        executor(task, 0, Settings()),
        reasoner(executor.Objects(), testing::Kb()),
        context(trace),
        planner(reasoner, context),
        perceiver(reasoner, context) {
    const Observation obs = Look();
    knowledge.goal = task.instruction;
    knowledge.objects = executor.Objects();
    knowledge.seen_objects = perceiver.ListObjects(obs);
    knowledge.scene_facts = perceiver.Facts(obs);
  }
  static WorldExecutorSettings Settings() {
    WorldExecutorSettings s;
    s.image_width = 640;
    s.image_height = 480;
    return s;
  }
  Observation Look() { return executor.Observe(perceiver.Wants()); }
  std::vector<std::string> Plan(const std::string& what) { return planner.Plan(what, knowledge); }
  // `subtask` failed: the planner's questions, answered by the perceiver in the current scene.
  void Fail(const std::string& subtask) {
    knowledge.attempts.push_back({subtask, 0, false, "timeout after 2 attempts", ""});
    Diagnosis d;
    d.subtask = subtask;
    d.after_attempts = static_cast<int>(knowledge.attempts.size());
    const Observation obs = Look();
    for (const auto& q : planner.WhyFailed(subtask, knowledge)) {
      d.answers.push_back(perceiver.Answer(q, obs, knowledge.objects));
    }
    knowledge.diagnoses.push_back(d);
  }

  Task task;
  WorldExecutor executor;
  Reasoner reasoner;
  Trace trace;
  RunContext context;
  OfflinePlanner planner;
  OfflinePerceiver perceiver;
  Knowledge knowledge;
};

TEST(Generality, AnotherDoorBehindTheLeversLock) {
  Story story("left_door_locked");
  EXPECT_EQ(story.Plan(story.task.instruction),
            std::vector<std::string>{"open wooden_cabinet_left_door"});
  story.Fail("open wooden_cabinet_left_door");
  EXPECT_EQ(story.Plan("open wooden_cabinet_left_door"),
            (std::vector<std::string>{"pull red_lever", "open wooden_cabinet_left_door"}));
}

TEST(Generality, AnObjectToFindBehindADoorAKettleBlocks) {
  Story story("apple_in_microwave");
  EXPECT_EQ(std::count(story.knowledge.seen_objects.begin(), story.knowledge.seen_objects.end(),
                       "green_apple"),
            0);
  EXPECT_EQ(story.Plan(story.task.instruction), std::vector<std::string>{"open microwave_door"});
  story.Fail("open microwave_door");
  const auto replan = story.Plan("open microwave_door");
  ASSERT_EQ(replan.size(), 2u);
  EXPECT_EQ(replan[0].rfind("move blue_kettle away from microwave_door", 0), 0u) << replan[0];
  EXPECT_EQ(replan[1], "open microwave_door");
}

TEST(Generality, AColourDescribedByNegation) {
  Story story("not_red_cube");
  EXPECT_EQ(story.Plan(story.task.instruction), std::vector<std::string>{"put yellow_cube on crate"});
}

}  // namespace
}  // namespace replan::reasoner
