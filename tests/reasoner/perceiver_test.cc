// The offline perceiver and verifier on rendered scenes (depth + segmentation, no physics run).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>

#include "reasoner_fixture.h"
#include "replan/agent/trace.h"

namespace replan::reasoner {
namespace {

// A task's seeded initial scene, looked at by the offline roles.
struct Look {
  Look(const std::string& task, uint64_t seed = 0)
      : executor(LoadTask(task), seed, Settings()),
        reasoner(executor.Objects(), testing::Kb()),
        context(trace),
        perceiver(reasoner, context),
        verifier(reasoner, context) {}
  static WorldExecutorSettings Settings() {
    WorldExecutorSettings s;
    s.image_width = 640;  // half the perceiver's usual size keeps the tests quick
    s.image_height = 480;
    return s;
  }
  Observation Observe() { return executor.Observe(perceiver.Wants()); }
  // Sets articulation `name` to `value` (rad or m) and updates the kinematics.
  void SetJoint(const std::string& name, double value) {
    const Articulation* a = executor.world().scene().FindArticulation(name);
    ASSERT_NE(a, nullptr) << name;
    mjData* d = executor.world().data();
    d->qpos[a->qpos_adr] = value;
    mj_forward(executor.world().model(), d);
  }
  bool HasFact(const std::vector<std::string>& facts, const std::string& fact) {
    return std::find(facts.begin(), facts.end(), fact) != facts.end();
  }

  WorldExecutor executor;
  Reasoner reasoner;
  Trace trace;
  RunContext context;
  OfflinePerceiver perceiver;
  OfflineVerifier verifier;
};

TEST(OfflinePerceiver, SeesTheBlockThroughTheHandlesInTheWayOfTheDoor) {
  Look look("t3");
  const Observation obs = look.Observe();
  ASSERT_EQ(obs.views.size(), 7u);  // the nominal view and K = 6 variants
  auto seen = look.perceiver.ListObjects(obs);
  EXPECT_TRUE(look.HasFact(seen, "red_block"));
  EXPECT_TRUE(look.HasFact(seen, "yellow_cube"));
  auto facts = look.perceiver.Facts(obs);
  EXPECT_TRUE(look.HasFact(facts, "closed(wooden_cabinet_right_door)"));
  PerceiverAnswer a = look.perceiver.Answer("what is blocking wooden_cabinet_right_door?", obs, {});
  EXPECT_GE(a.agreeing_variants, 4) << a.answer;
  EXPECT_EQ(a.variants, 6);
  EXPECT_TRUE(look.HasFact(a.facts, "blocks(red_block, wooden_cabinet_right_door)")) << a.answer;
  // Its length, from its points: the block is 0.40 m long.
  auto extent = std::find_if(a.facts.begin(), a.facts.end(),
                             [](const std::string& f) { return f.rfind("extent(red_block", 0) == 0; });
  ASSERT_NE(extent, a.facts.end());
  const double length = std::stod(extent->substr(extent->find(',') + 1));
  EXPECT_NEAR(length, 0.40, 0.05);
}

TEST(OfflinePerceiver, NothingBlocksTheDoorWithoutTheBlock) {
  Look look("t2");
  const Observation obs = look.Observe();
  PerceiverAnswer a = look.perceiver.Answer("what is blocking wooden_cabinet_right_door?", obs, {});
  EXPECT_TRUE(look.HasFact(a.facts, "nothing_blocks(wooden_cabinet_right_door)")) << a.answer;
}

TEST(OfflinePerceiver, TheKettleStandsInTheWayOfTheMicrowaveDoor) {
  Look look("t4");
  const Observation obs = look.Observe();
  PerceiverAnswer a = look.perceiver.Answer("What is blocking microwave_door?", obs, {});
  EXPECT_TRUE(look.HasFact(a.facts, "blocks(blue_kettle, microwave_door)")) << a.answer;
}

TEST(OfflinePerceiver, FindsTheLeverAndMissesTheHiddenCube) {
  Look look("t5");
  const Observation obs = look.Observe();
  auto seen = look.perceiver.ListObjects(obs);
  EXPECT_FALSE(look.HasFact(seen, "blue_cube"));
  EXPECT_TRUE(look.HasFact(seen, "red_lever"));
  PerceiverAnswer a = look.perceiver.Answer("which actuators and sensors are there?", obs, {});
  EXPECT_TRUE(look.HasFact(a.facts, "actuator(red_lever)")) << a.answer;
  a = look.perceiver.Answer("where is blue_cube?", obs, {});
  EXPECT_TRUE(look.HasFact(a.facts, "hidden(blue_cube)")) << a.answer;
}

TEST(OfflinePerceiver, TheSensorPadIsAnUnlockerAndTheWeightIsHidden) {
  Look look("t8");
  const Observation obs = look.Observe();
  auto seen = look.perceiver.ListObjects(obs);
  EXPECT_FALSE(look.HasFact(seen, "weight"));
  PerceiverAnswer a = look.perceiver.Answer("which actuators and sensors are there?", obs, {});
  EXPECT_TRUE(look.HasFact(a.facts, "pressure_sensor(green_sensor_pad)")) << a.answer;
}

TEST(OfflinePerceiver, TheWrongCubeIsSeenInTheCrate) {
  for (uint64_t seed : {0, 1, 2, 3}) {
    Look look("t7", seed);
    const auto objects = look.executor.Objects();
    std::string crate_colour;
    for (const auto& o : objects) {
      if (o.name == "crate") crate_colour = o.colour;
    }
    const std::string wrong = crate_colour == "red" ? "yellow_cube" : "red_cube";
    const Observation obs = look.Observe();
    PerceiverAnswer a = look.perceiver.Answer("what is in or on crate?", obs, {});
    const bool in = look.HasFact(a.facts, "inside(" + wrong + ", crate)") ||
                    look.HasFact(a.facts, "on(" + wrong + ", crate)");
    EXPECT_TRUE(in) << "seed " << seed << ": " << a.answer;
    EXPECT_EQ(a.objects, std::vector<std::string>{wrong}) << "seed " << seed;
  }
}

TEST(OfflinePerceiver, ADoorsStateComesFromItsGeometry) {
  Look look("t1");
  auto state = [&](double angle) {
    look.SetJoint("wooden_cabinet_right_door", angle);
    PerceiverAnswer a = look.perceiver.Answer("is wooden_cabinet_right_door open?", look.Observe(), {});
    return a.facts.empty() ? std::string("?") : a.facts.front();
  };
  EXPECT_EQ(state(0.0), "closed(wooden_cabinet_right_door)");
  EXPECT_EQ(state(0.7), "ajar(wooden_cabinet_right_door)");
  EXPECT_EQ(state(1.5), "open(wooden_cabinet_right_door)");
  EXPECT_TRUE(look.verifier.ConfirmGoal("Open the wooden cabinet.", look.Observe()).accept);
  look.SetJoint("wooden_cabinet_right_door", 0.2);
  EXPECT_FALSE(look.verifier.ConfirmGoal("Open the wooden cabinet.", look.Observe()).accept);
}

TEST(OfflineVerifier, AnEarlyGoalCheckAcceptsOnlyWhatTheViewsShow) {
  Look look("t1");
  EXPECT_TRUE(look.verifier.ConfirmsGoalEarly());
  EXPECT_FALSE(look.verifier.ConfirmGoalEarly("Open the wooden cabinet.", look.Observe()).accept);
  look.SetJoint("wooden_cabinet_right_door", 1.5);
  EXPECT_TRUE(look.verifier.ConfirmGoalEarly("Open the wooden cabinet.", look.Observe()).accept);
  // "away" is no statement a view judges: taken as done once the plan has ended, never before.
  const std::string away = "Move the red block away from the wooden cabinet.";
  EXPECT_TRUE(look.verifier.ConfirmGoal(away, look.Observe()).accept);
  Verdict early = look.verifier.ConfirmGoalEarly(away, look.Observe());
  EXPECT_FALSE(early.accept);
  EXPECT_NE(early.reason.find("cannot be seen"), std::string::npos) << early.reason;
}

TEST(OfflineVerifier, ADiagnosisMustNameAMovableCauseTheViewsAgreeOn) {
  Look look("t3");
  const Observation obs = look.Observe();
  Diagnosis d;
  d.subtask = "open wooden_cabinet_right_door";
  d.answers.push_back(look.perceiver.Answer("what is blocking wooden_cabinet_right_door?", obs, {}));
  const auto objects = look.executor.Objects();
  EXPECT_TRUE(look.verifier.CheckDiagnosis(d, objects).accept);
  auto with = [&](PerceiverAnswer a) {
    Diagnosis x = d;
    x.answers = {std::move(a)};
    return x;
  };
  PerceiverAnswer wrong = d.answers.front();
  wrong.facts = {"blocks(wooden_cabinet, wooden_cabinet_right_door)"};
  wrong.objects = {"wooden_cabinet"};
  EXPECT_FALSE(look.verifier.CheckDiagnosis(with(wrong), objects).accept);
  PerceiverAnswer split = d.answers.front();
  split.agreeing_variants = 3;
  split.variants = 6;
  EXPECT_FALSE(look.verifier.CheckDiagnosis(with(split), objects).accept);
  PerceiverAnswer invented = d.answers.front();
  invented.objects = {"purple_elephant"};
  EXPECT_FALSE(look.verifier.CheckDiagnosis(with(invented), objects).accept);
}

TEST(OfflinePerceiver, EveryCallIsCountedAndTraced) {
  Look look("t2");
  const Observation obs = look.Observe();
  look.perceiver.ListObjects(obs);
  look.perceiver.Answer("where is yellow_cube?", obs, {});
  EXPECT_EQ(look.context.role_calls(), 2);
  EXPECT_EQ(look.context.stats().at("perceiver").calls, 2);
}

}  // namespace
}  // namespace replan::reasoner
