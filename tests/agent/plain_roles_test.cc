// The loop with roles that are plain C++ (no ChatModel anywhere): it needs only roles.h, an
// Executor and a RunContext, and counts what the roles reserved.
#include <gtest/gtest.h>

#include <algorithm>

#include "fakes.h"
#include "replan/agent/replan_loop.h"
#include "replan/agent/roles.h"
#include "replan/agent/run_context.h"

namespace replan {
namespace {

using testing::FakeExecutor;

// Every call of a role reserves one request and counts it, as an offline backend would.
class Counting {
 public:
  Counting(RunContext& run, const char* role) : run_(run), role_(role) {}
  void Call() {
    run_.Reserve(1);
    RoleStats delta;
    delta.calls = 1;
    delta.latency_s = 0.001;
    run_.Add(role_, delta);
    ++calls;
  }
  int calls = 0;

 private:
  RunContext& run_;
  const char* role_;
};

bool Has(const std::string& text, const char* word) { return text.find(word) != std::string::npos; }

class PlainPlanner : public HighLevelPlanner, public Counting {
 public:
  explicit PlainPlanner(RunContext& run) : Counting(run, "planner") {}
  std::vector<std::string> Plan(const std::string& task, const Knowledge& knowledge) override {
    Call();
    seen_facts = knowledge.scene_facts;
    if (task.rfind("Open", 0) == 0) {
      const bool jammed = std::any_of(
          knowledge.diagnoses.begin(), knowledge.diagnoses.end(), [](const Diagnosis& d) {
            return !d.answers.empty() && !d.answers[0].facts.empty() &&
                   Has(d.answers[0].facts[0], "through(red_block");
          });
      if (jammed) return {"Move the red block away from the cabinet handles", task};
      return {task};
    }
    return {"Open the wooden cabinet", "Place the yellow cube inside the wooden cabinet"};
  }
  std::vector<std::string> WhyFailed(const std::string&, const Knowledge&) override {
    Call();
    return {"What passes through the handles?"};
  }
  std::vector<std::string> seen_facts;
};

class PlainPerceiver : public Perceiver, public Counting {
 public:
  explicit PlainPerceiver(RunContext& run) : Counting(run, "perceiver") {}
  ObservationRequest Wants() const override { return {true, 2, false}; }
  std::vector<std::string> ListObjects(const Observation& observation) override {
    Call();
    views = static_cast<int>(observation.views.size());
    return {"wooden_cabinet", "red_block", "yellow_cube"};
  }
  std::vector<std::string> Facts(const Observation&) override {
    return {"closed(wooden_cabinet_right_door)"};
  }
  PerceiverAnswer Answer(const std::string& question, const Observation&,
                         const std::vector<ObjectEntry>&) override {
    Call();
    PerceiverAnswer a;
    a.question = question;
    a.answer = "The red block passes through the handles.";
    a.agreeing_variants = 3;
    a.variants = 3;
    a.objects = {"red_block", "wooden_cabinet"};
    a.facts = {"through(red_block, wooden_cabinet_right_handle)"};
    return a;
  }
  int views = 0;
};

class PlainTranslator : public Translator, public Counting {
 public:
  explicit PlainTranslator(RunContext& run) : Counting(run, "translator") {}
  std::string Program(const TranslatorInput& input) override {
    Call();
    valid_names = input.valid_names;
    if (Has(input.subtask, "red block")) return testing::kRemoveBlockProgram;
    if (Has(input.subtask, "cube")) return testing::kPlaceProgram;
    return testing::kOpenProgram;
  }
  std::vector<std::string> valid_names;
};

class PlainVerifier : public Verifier, public Counting {
 public:
  explicit PlainVerifier(RunContext& run) : Counting(run, "verifier") {}
  ObservationRequest Wants() const override { return {false, 0, true}; }
  Verdict CheckPlan(const std::string&, const std::vector<std::string>&,
                    const Knowledge&) override {
    Call();
    return {true, "fine"};
  }
  Verdict CheckProgram(const std::string&, const std::string&, const Knowledge&) override {
    Call();
    return {true, "fine"};
  }
  Verdict CheckDiagnosis(const Diagnosis&, const std::vector<ObjectEntry>&) override {
    Call();
    return {true, "fine"};
  }
  Verdict ConfirmGoal(const std::string&, const Observation&) override {
    Call();
    return {true, "the cube is inside"};
  }
};

TEST(ReplanLoop, RunsWithPlainRolesAndCountsWhatTheyReserved) {
  FakeExecutor executor;
  Trace trace;
  RunContext run(trace, 100);
  PlainPlanner planner(run);
  PlainPerceiver perceiver(run);
  PlainTranslator translator(run);
  PlainVerifier verifier(run);
  ReplanLoop loop({}, {&planner, &perceiver, &translator, &verifier}, executor, run);
  RunSummary s = loop.Run("Place the yellow cube inside the wooden cabinet.");

  EXPECT_TRUE(s.agent_success);
  EXPECT_TRUE(executor.cube_inside);
  EXPECT_EQ(s.stop_reason, "");
  EXPECT_EQ(s.replans, 1);
  EXPECT_EQ(s.motion_calls, 4);  // open (fails), remove, open, place
  // The observation asked is the union of what the perceiver and the verifier want.
  EXPECT_TRUE(executor.last_request.geometry);
  EXPECT_EQ(executor.last_request.variants, 2);
  EXPECT_TRUE(executor.last_request.wrist);
  EXPECT_EQ(perceiver.views, 1);  // the fake executor shows one view whatever is asked
  // What the perceiver reported reached the knowledge the planner reads.
  EXPECT_EQ(planner.seen_facts, std::vector<std::string>{"closed(wooden_cabinet_right_door)"});
  ASSERT_EQ(s.knowledge.diagnoses.size(), 1u);
  EXPECT_EQ(s.knowledge.diagnoses[0].answers.at(0).facts.at(0),
            "through(red_block, wooden_cabinet_right_handle)");
  // The loop hands the translator every name a program may use.
  EXPECT_NE(std::find(translator.valid_names.begin(), translator.valid_names.end(),
                      "wooden_cabinet_right_door"),
            translator.valid_names.end());
  EXPECT_NE(std::find(translator.valid_names.begin(), translator.valid_names.end(), "palm"),
            translator.valid_names.end());
  // Role calls are what the fakes reserved, per role and in all.
  const int total = planner.calls + perceiver.calls + translator.calls + verifier.calls;
  EXPECT_GT(planner.calls, 0);
  EXPECT_GT(perceiver.calls, 0);
  EXPECT_GT(verifier.calls, 0);
  EXPECT_EQ(s.model_calls, total);
  EXPECT_EQ(s.roles["planner"].calls, planner.calls);
  EXPECT_EQ(s.roles["perceiver"].calls, perceiver.calls);
  EXPECT_EQ(s.roles["translator"].calls, translator.calls);
  EXPECT_EQ(s.roles["verifier"].calls, verifier.calls);
  EXPECT_EQ(s.input_tokens, 0);
}

TEST(ReplanLoop, PlainRolesStopAtTheRunsRoleCallLimit) {
  FakeExecutor executor;
  Trace trace;
  RunContext run(trace, 3);
  PlainPlanner planner(run);
  PlainPerceiver perceiver(run);
  PlainTranslator translator(run);
  PlainVerifier verifier(run);
  ReplanLoop loop({}, {&planner, &perceiver, &translator, &verifier}, executor, run);
  RunSummary s = loop.Run("Place the yellow cube inside the wooden cabinet.");
  EXPECT_EQ(s.stop_reason, "model call limit");
  EXPECT_EQ(s.model_calls, 3);
  EXPECT_FALSE(s.agent_success);
}

}  // namespace
}  // namespace replan

namespace replan {
namespace {

// A subtask replanned into steps of its own: the report for its diagnosis is its own last
// motion and, after it, the latest motion of those steps, whose state the pictures show.
TEST(Knowledge, TheLastReportOfAReplannedSubtaskNamesTheLatestMotionSinceItsOwn) {
  Knowledge k;
  k.attempts.push_back({"Push the kettle away", 1, false, "stalled after 2 attempts", "p1"});
  EXPECT_EQ(k.LastReport("Push the kettle away"), "stalled after 2 attempts");
  k.attempts.push_back({"Put the kettle on the cabinet", 2, false, "timeout after 1 attempt", "p2"});
  const std::string report = k.LastReport("Push the kettle away");
  EXPECT_EQ(report.rfind("stalled after 2 attempts", 0), 0u) << report;
  EXPECT_NE(report.find("the latest motion since, for \"Put the kettle on the cabinet\" (depth 2), "
                        "FAILED: timeout after 1 attempt"),
            std::string::npos)
      << report;
  // A subtask that never ran a motion of its own says so.
  EXPECT_EQ(k.LastReport("Open the door").rfind("no motion of its own", 0), 0u);
}

}  // namespace
}  // namespace replan
