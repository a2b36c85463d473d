// The cabinet scene, a fresh World of it per test, and programs compiled against its state.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "replan/control/cost.h"
#include "replan/sim/world.h"

namespace replan {

class CabinetFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = Scene::Load("cabinet").release(); }
  static void TearDownTestSuite() {
    delete scene_;
    scene_ = nullptr;
  }
  void SetUp() override { world_ = std::make_unique<World>(*scene_); }

  Cost Compile(const std::string& text) {
    ParseResult parsed = ParseRewardProgram(text, NamesOf(*scene_));
    EXPECT_TRUE(parsed.ok()) << FormatProgramErrors(parsed.errors());
    return Cost::Compile(parsed.program(), *scene_, world_->data());
  }
  const mjtNum* Pos(const std::string& name) {
    return world_->data()->xpos + 3 * scene_->FindObject(name)->body_id;
  }
  const mjtNum* SitePos(const std::string& site) {
    return world_->data()->site_xpos + 3 * mj_name2id(scene_->model(), mjOBJ_SITE, site.c_str());
  }

  inline static Scene* scene_ = nullptr;
  std::unique_ptr<World> world_;
};

// The smooth norm of a one-dimensional residual r with smoothing q.
inline double Smooth(double r, double q) { return std::sqrt(r * r + q * q) - q; }

}  // namespace replan
