// Deeply nested predicates: nesting beyond kMaxPredicateDepth is a PredicateError naming the
// column (a task file adds its file and line), and long and/or chains evaluate without recursing
// once per operand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "replan/bench/predicate.h"
#include "replan/bench/task.h"
#include "replan/common/error.h"

namespace replan {
namespace {

class DeepPredicates : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = Scene::Load("cabinet").release(); }
  static void TearDownTestSuite() { delete scene_; }

  // The column and message of parsing `text`, or column 0 when it parses.
  static PredicateError ParseError(const std::string& text) {
    try {
      Predicate::Parse(text, *scene_);
    } catch (const PredicateError& e) {
      return e;
    }
    return PredicateError(0, "(no error)");
  }
  static std::string Repeat(const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
  }

  static Scene* scene_;
};
Scene* DeepPredicates::scene_ = nullptr;

TEST_F(DeepPredicates, TwentyThousandParenthesesAreAnError) {
  const std::string text = Repeat("(", 20000) + "true" + Repeat(")", 20000);
  const PredicateError e = ParseError(text);
  EXPECT_EQ(e.column(), 101);
  EXPECT_NE(e.message().find("nests deeper than 100 levels"), std::string::npos) << e.what();
}

TEST_F(DeepPredicates, AHundredThousandNotsAreAnError) {
  const PredicateError e = ParseError(Repeat("not ", 100000) + "true");
  EXPECT_EQ(e.column(), 401);
  EXPECT_NE(e.message().find("nests deeper"), std::string::npos) << e.what();
}

TEST_F(DeepPredicates, NestingUpToTheLimitParsesAndEvaluates) {
  const int n = 100;  // kMaxPredicateDepth
  EXPECT_TRUE(Predicate::Parse(Repeat("(", n) + "true" + Repeat(")", n), *scene_)
                  .Evaluate(PredicateContext{}));
  EXPECT_FALSE(Predicate::Parse(Repeat("not ", n - 1) + "true", *scene_)
                   .Evaluate(PredicateContext{}));
}

TEST_F(DeepPredicates, FiftyThousandAndsEvaluate) {
  EXPECT_TRUE(Predicate::Parse(Repeat("true and ", 50000) + "true", *scene_)
                  .Evaluate(PredicateContext{}));
  EXPECT_FALSE(Predicate::Parse(Repeat("true and ", 50000) + "false", *scene_)
                   .Evaluate(PredicateContext{}));
  EXPECT_TRUE(Predicate::Parse(Repeat("false or ", 50000) + "true", *scene_)
                  .Evaluate(PredicateContext{}));
  EXPECT_TRUE(Predicate::Parse(Repeat("(true and false) or ", 20000) + "true", *scene_)
                  .Evaluate(PredicateContext{}));
}

TEST_F(DeepPredicates, TaskFilesNameTheFileLineAndColumn) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("replan_deep_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "deep.yaml";
  std::ofstream(file) << "id: deep\nscene: cabinet\ninstruction: Open it.\ntime_budget_s: 60\n"
                      << "mechanisms:\n  - lock: wooden_cabinet_right_door\n"
                      << "    unlocked_while: \"" << Repeat("not ", 100000) << "true\"\n"
                      << "success: true\n";
  std::string message = "(no error)";
  try {
    LoadTask(file.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  std::filesystem::remove_all(dir);
  EXPECT_NE(message.find("deep.yaml:7: mechanisms[0].unlocked_while: column 401: the predicate "
                         "nests deeper than 100 levels"),
            std::string::npos)
      << message.substr(0, 300);
}

}  // namespace
}  // namespace replan
