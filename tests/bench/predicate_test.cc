// The predicate language: parse errors name the column and the valid names; evaluation of
// joint/fraction/distance/on/inside/same_colour/and/or/not on a cabinet World set up by hand.
#include "replan/bench/predicate.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "replan/sim/world.h"

namespace replan {
namespace {

class CabinetPredicates : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = Scene::Load("cabinet").release(); }
  static void TearDownTestSuite() { delete scene_; }
  void SetUp() override { world_ = std::make_unique<World>(*scene_); }

  bool Eval(const std::string& text) { return Predicate::Parse(text, *scene_).Evaluate(*world_); }
  // The PredicateError of parsing `text`.
  static PredicateError ParseError(const std::string& text) {
    try {
      Predicate::Parse(text, *scene_);
    } catch (const PredicateError& e) {
      return e;
    }
    return PredicateError(0, "(no error)");
  }
  void SetBody(const std::string& object, double x, double y, double z) {
    mjtNum* q = world_->data()->qpos + scene_->FindObject(object)->free_qpos_adr;
    q[0] = x;
    q[1] = y;
    q[2] = z;
    mj_forward(world_->model(), world_->data());
  }
  void SetJoint(const std::string& name, double value) {
    world_->data()->qpos[scene_->FindArticulation(name)->qpos_adr] = value;
    mj_forward(world_->model(), world_->data());
  }

  static Scene* scene_;
  std::unique_ptr<World> world_;
};
Scene* CabinetPredicates::scene_ = nullptr;

TEST_F(CabinetPredicates, JointComparesTheJointValue) {
  SetJoint("wooden_cabinet_right_door", 1.0);
  EXPECT_TRUE(Eval("joint(wooden_cabinet_right_door) >= 0.9"));
  EXPECT_FALSE(Eval("joint(wooden_cabinet_right_door) > 1.1"));
  EXPECT_TRUE(Eval("joint(wooden_cabinet) < 1.1"));  // the object's default articulation
  EXPECT_TRUE(Eval("joint(wooden_cabinet_left_door) <= 0"));
}

TEST_F(CabinetPredicates, FractionMeasuresFromClosedToOpen) {
  SetJoint("wooden_cabinet_left_door", -0.75);  // open is -1.5
  EXPECT_TRUE(Eval("fraction(wooden_cabinet_left_door) >= 0.49"));
  EXPECT_TRUE(Eval("fraction(wooden_cabinet_left_door) <= 0.51"));
}

TEST_F(CabinetPredicates, DistanceIsBetweenPoints) {
  SetBody("yellow_cube", 0.3, -0.3, 0.03);
  SetBody("red_block", 0.3, -0.2, 0.022);
  EXPECT_TRUE(Eval("distance(yellow_cube, red_block) < 0.11"));
  EXPECT_FALSE(Eval("distance(yellow_cube, red_block) < 0.09"));
  // Parts are points too: the block's left side is 17 cm along its +y.
  EXPECT_TRUE(Eval("distance(red_block_left_side, red_block) < 0.171"));
}

TEST_F(CabinetPredicates, OnNeedsContactFromAboveAndTheFootprint) {
  SetBody("red_block", 0.3, -0.3, 0.022);            // top at 0.044
  SetBody("yellow_cube", 0.3, -0.25, 0.044 + 0.03);  // resting on it
  EXPECT_TRUE(Eval("on(yellow_cube, red_block)"));
  EXPECT_FALSE(Eval("on(red_block, yellow_cube)"));
  SetBody("yellow_cube", 0.3, -0.25, 0.044 + 0.08);  // 5 cm above
  EXPECT_FALSE(Eval("on(yellow_cube, red_block)"));
  SetBody("yellow_cube", 0.36, -0.25, 0.044 + 0.03);  // beside the 4.4 cm wide block
  EXPECT_FALSE(Eval("on(yellow_cube, red_block)"));
}

TEST_F(CabinetPredicates, InsideUsesTheInsidePartWhenThereIsOne) {
  mj_forward(world_->model(), world_->data());
  const auto target =
      scene_->PointPosition(world_->data(), *scene_->FindPoint("wooden_cabinet_inside"));
  SetBody("yellow_cube", target[0], target[1], target[2] + 0.03);
  EXPECT_TRUE(Eval("inside(yellow_cube, wooden_cabinet)"));
  SetBody("yellow_cube", target[0], target[1] + 0.08, target[2]);
  EXPECT_FALSE(Eval("inside(yellow_cube, wooden_cabinet)"));
}

TEST_F(CabinetPredicates, InsideUsesTheBoxOtherwise) {
  SetBody("red_block", 0.3, -0.3, 0.022);  // 0.044 x 0.4 x 0.044
  SetBody("yellow_cube", 0.3, -0.15, 0.022);
  EXPECT_TRUE(Eval("inside(yellow_cube, red_block)"));
  SetBody("yellow_cube", 0.3, -0.05, 0.022);
  EXPECT_FALSE(Eval("inside(yellow_cube, red_block)"));
}

TEST_F(CabinetPredicates, LogicFollowsNotAndOrPrecedence) {
  EXPECT_TRUE(Eval("true or false and false"));  // or binds loosest
  EXPECT_FALSE(Eval("(true or false) and false"));
  EXPECT_FALSE(Eval("not true and false"));
  EXPECT_TRUE(Eval("not (true and false)"));
  EXPECT_TRUE(Eval("not not true"));
  SetJoint("wooden_cabinet_right_door", 1.5);
  EXPECT_TRUE(
      Eval("joint(wooden_cabinet_right_door) >= 1.4 or joint(wooden_cabinet_left_door) <= -1.4"));
  EXPECT_FALSE(
      Eval("joint(wooden_cabinet_right_door) >= 1.4 and joint(wooden_cabinet_left_door) <= -1.4"));
}

TEST_F(CabinetPredicates, SameColourComparesTheTasksColours) {
  EXPECT_FALSE(Eval("same_colour(yellow_cube, red_block)"));  // catalogue colours
  const Predicate p = Predicate::Parse("same_colour(yellow_cube, red_block)", *scene_);
  std::vector<std::string> colours = {"brown", "red", "red"};
  EXPECT_TRUE(p.Evaluate(*world_, nullptr, &colours));
}

TEST_F(CabinetPredicates, VisibleWithoutARendererFailsClearly) {
  const Predicate p = Predicate::Parse("visible(yellow_cube)", *scene_);
  EXPECT_TRUE(p.needs_renderer());
  try {
    p.Evaluate(*world_);
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("visible(yellow_cube) needs a renderer"),
              std::string::npos);
  }
}

struct ParseErrorCase {
  std::string text;
  int column;
  std::string fragment;
};

TEST_F(CabinetPredicates, ParseErrorsNameTheColumnAndWhatWasExpected) {
  const ParseErrorCase cases[] = {
      {"jiont(wooden_cabinet) >= 1", 1,
       "unknown function 'jiont' (did you mean 'joint'?); valid functions: joint, fraction, "
       "distance, on, inside, visible, same_colour"},
      {"joint(wooden_cabnet) >= 1", 7,
       "unknown articulation 'wooden_cabnet' in scene 'cabinet'; closest articulations: "
       "wooden_cabinet"},
      {"on(yellow_cube, red_blok)", 17,
       "unknown object 'red_blok' in scene 'cabinet'; closest objects: red_block"},
      {"distance(palm, yelow_cube) < 0.1", 16, "unknown point 'yelow_cube'"},
      {"joint(wooden_cabinet)", 22, "is a number: compare it with <, <=, > or >=, not the end"},
      {"joint(wooden_cabinet) == 1", 23, "comparisons are <, <=, > and >="},
      {"joint(wooden_cabinet) >= open", 26, "expected a number after '>='"},
      {"on(yellow_cube red_block)", 16, "expected ',' or ')'"},
      {"(true and false", 16, "expected ')', not the end"},
      {"true false", 6, "expected 'and', 'or' or the end, not 'false'"},
      {"true && false", 6, "write 'and', 'or' and 'not'"},
      {"on(yellow_cube)", 1, "'on' takes 2 arguments (two objects), not 1"},
      {"visible(yellow_cube, 0)", 22, "pixel count of 'visible' must be a whole number within [1, 100000000]"},
      {"and true", 1, "'and' needs a condition on its left"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const PredicateError e = ParseError(c.text);
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_NE(e.message().find(c.fragment), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace replan
