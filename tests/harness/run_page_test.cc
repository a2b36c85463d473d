// The run page is made from the trace alone and shows what happened, escaped.
#include "replan/harness/run_page.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "replan/agent/trace.h"
#include "replan/common/error.h"

namespace replan {
namespace {

namespace fs = std::filesystem;

TEST(RunPage, ShowsPlansProgramsMotionsAnswersAndTheVideo) {
  const fs::path dir = fs::temp_directory_path() / "replan_run_page";
  fs::remove_all(dir);
  {
    Trace trace(dir);
    trace.Write({{"event", "config"}, {"task", "t3"}, {"instruction", "Put <the> cube in"}, {"seed", 2},
                 {"method", "replan"}, {"llm", "offline"}});
    const std::string file = trace.WriteImage(std::string("\x89PNG fake"), "scene");
    trace.Write({{"event", "image"}, {"file", file}, {"why", "start"}});
    trace.Write({{"event", "plan"}, {"task", "Put the cube in"}, {"depth", 0},
                 {"subtasks", {"open door", "put cube inside"}}});
    trace.Write({{"event", "subtask"}, {"subtask", "open door"}, {"depth", 0}});
    trace.Write({{"event", "program"}, {"valid", true}, {"program", "set_joint_fraction_reward(\"door\", 1)"}});
    trace.Write({{"event", "motion"}, {"summary", "timeout after 2 attempts"},
                 {"result", {{"success", false},
                             {"terms", {{{"label", "door"}, {"primary", true}, {"start_cost", 1.5},
                                         {"end_cost", 1.4}}}},
                             {"cost_curve", {{0.0, 1.5, 2.0}, {1.0, 1.45, 1.8}, {2.0, 1.4, 1.7}}}}}});
    trace.Write({{"event", "replan"}, {"subtask", "open door"}, {"stage", 1}, {"depth", 0}});
    trace.Write({{"event", "questions"}, {"questions", {"what is blocking door?"}}});
    trace.Write({{"event", "consensus"}, {"question", "what is blocking door?"}, {"answer", "red_block"},
                 {"agreeing_variants", 5}, {"variants", 6}, {"variant_answers", {"red_block", "none"}}});
    trace.Write({{"event", "goal_check"}, {"after", "open door"}, {"accept", false}, {"reason", "cube outside"}});
    trace.Write({{"event", "step_check"}, {"task", "put cube inside"}, {"accept", true}, {"reason", "it is in"}});
    trace.Write({{"event", "run_end"}, {"agent_success", true}, {"subtasks", 3}, {"wall_time_s", 12.0}});
    trace.Write({{"event", "task_result"}, {"task_success", true}, {"judged_by", "task predicate"}});
  }
  std::ofstream(dir / "run.mp4") << "not really a video";
  const std::string html = RunPageHtml(dir);
  EXPECT_NE(html.find("Put &lt;the&gt; cube in"), std::string::npos);
  EXPECT_EQ(html.find("<the>"), std::string::npos);
  EXPECT_NE(html.find("<li>open door</li>"), std::string::npos);
  EXPECT_NE(html.find("set_joint_fraction_reward(&quot;door&quot;, 1)"), std::string::npos);
  EXPECT_NE(html.find("timeout after 2 attempts"), std::string::npos);
  EXPECT_NE(html.find("5 of 6 views agree"), std::string::npos);
  EXPECT_NE(html.find("<polyline"), std::string::npos) << "the motion's cost curve";
  EXPECT_NE(html.find("goal check after “open door”"), std::string::npos);
  EXPECT_NE(html.find("verifier: accepted — it is in"), std::string::npos);
  EXPECT_NE(html.find("cost over 2.0 s simulated"), std::string::npos);
  EXPECT_NE(html.find("<video controls src=\"run.mp4\">"), std::string::npos);
  EXPECT_NE(html.find("img_0000_scene.png"), std::string::npos);
  EXPECT_NE(html.find("by the task's predicate"), std::string::npos);
  EXPECT_TRUE(fs::exists(WriteRunPage(dir)));
}

TEST(RunPage, AFolderWithoutATraceIsAnError) {
  EXPECT_THROW(RunPageHtml(fs::temp_directory_path() / "replan_no_such_run"), InputError);
}

}  // namespace
}  // namespace replan
