// The MPC on a tiny model: a point mass on a plane driven by a PD servo to sampled targets.
#include "replan/control/predictive_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace replan {
namespace {

constexpr char kPointMass[] = R"(
<mujoco>
  <compiler autolimits="true"/>
  <option timestep="0.01"/>
  <worldbody>
    <body name="mass">
      <joint name="x" type="slide" axis="1 0 0" damping="0.5"/>
      <joint name="y" type="slide" axis="0 1 0" damping="0.5"/>
      <geom type="sphere" size="0.05" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor joint="x" ctrlrange="-20 20"/>
    <motor joint="y" ctrlrange="-20 20"/>
  </actuator>
</mujoco>)";

// Action (x, y) = position target tracked by a PD law within the force limits.
class PointMassServo : public Servo {
 public:
  std::unique_ptr<Servo> Clone() const override { return std::make_unique<PointMassServo>(*this); }
  void Reserve(const mjModel*, int) override {}
  void Apply(const mjModel*, mjData* d, const Action& a, int) override {
    for (int i = 0; i < 2; ++i) {
      d->ctrl[i] = std::clamp(100 * (a[i] - d->qpos[i]) - 20 * d->qvel[i], -20.0, 20.0);
    }
  }
  Action CurrentAction(const mjData* d) const override { return {d->qpos[0], d->qpos[1], 0, 0, 0}; }
  const Action& lower() const override { return lower_; }
  const Action& upper() const override { return upper_; }
  bool active(int i) const override { return i < 2; }

 private:
  Action lower_{-1, -1, 0, 0, 0};
  Action upper_{1, 1, 0, 0, 0};
};

class PointMassTest : public ::testing::Test {
 protected:
  void SetUp() override {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    mj_makeEmptyFileVFS(&vfs, "pm.xml", sizeof(kPointMass));
    int file = mj_findFileVFS(&vfs, "pm.xml");
    std::memcpy(vfs.filedata[file], kPointMass, sizeof(kPointMass));
    char error[500] = "";
    model_ = mj_loadXML("pm.xml", &vfs, error, sizeof(error));
    mj_deleteVFS(&vfs);
    ASSERT_NE(model_, nullptr) << error;
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);
    // Cost: distance of the mass to (0.6, -0.4).
    CostTerm term;
    term.kind = TermKind::kMinimizeDistance;
    term.a = {PointRef::Kind::kBody, mj_name2id(model_, mjOBJ_BODY, "mass"), -1, nullptr};
    term.b_fixed = true;
    term.fixed_b = {0.6, -0.4, 0};
    term.primary = true;
    cost_.AddTerm(term);
  }
  void TearDown() override {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }

  // Runs `iterations` control steps of 5 physics steps; returns the final distance to target.
  double Drive(SamplingSettings settings, int iterations, std::vector<double>* trace = nullptr,
               SamplingStats* stats = nullptr) {
    mj_resetData(model_, data_);
    mj_forward(model_, data_);
    PredictiveSampling planner(model_, servo_, settings);
    planner.SetCost(&cost_);
    planner.ResetPolicy(servo_.CurrentAction(data_), data_->time);
    for (int it = 0; it < iterations; ++it) {
      double best = planner.Optimize(data_);
      if (trace) trace->push_back(best);
      for (int k = 0; k < 5; ++k) {
        mj_step1(model_, data_);
        servo_.Apply(model_, data_, planner.ActionAt(data_->time), 0);
        mj_step2(model_, data_);
      }
    }
    if (stats) *stats = planner.stats();
    return std::hypot(data_->qpos[0] - 0.6, data_->qpos[1] + 0.4);
  }

  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  PointMassServo servo_;
  Cost cost_;
};

TEST_F(PointMassTest, DrivesTheMassToItsTarget) {
  SamplingSettings settings;
  settings.num_rollouts = 20;
  settings.rollout_timestep_s = 0.01;
  settings.num_threads = 1;
  EXPECT_LT(Drive(settings, 100), 0.02);
}

TEST_F(PointMassTest, EverySplineKindReachesTheTarget) {
  for (SplineKind kind : {SplineKind::kZero, SplineKind::kLinear, SplineKind::kCubic}) {
    SamplingSettings settings;
    settings.num_rollouts = 20;
    settings.rollout_timestep_s = 0.01;
    settings.spline = kind;
    settings.num_knots = 4;
    EXPECT_LT(Drive(settings, 100), 0.03) << SplineKindName(kind);
  }
}

TEST_F(PointMassTest, SameSeedAndThreadsGiveIdenticalResults) {
  SamplingSettings settings;
  settings.num_rollouts = 16;
  settings.rollout_timestep_s = 0.01;
  settings.num_threads = 2;
  settings.seed = 42;
  std::vector<double> first, second;
  double d1 = Drive(settings, 30, &first);
  double d2 = Drive(settings, 30, &second);
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(first, second);
  // Each rollout draws its own noise, so the thread count does not change the answer either.
  settings.num_threads = 1;
  std::vector<double> single;
  EXPECT_EQ(Drive(settings, 30, &single), d1);
  EXPECT_EQ(single, first);
}

TEST_F(PointMassTest, DifferentSeedsExploreDifferently) {
  SamplingSettings settings;
  settings.num_rollouts = 16;
  settings.rollout_timestep_s = 0.01;
  std::vector<double> a, b;
  settings.seed = 1;
  Drive(settings, 10, &a);
  settings.seed = 2;
  Drive(settings, 10, &b);
  EXPECT_NE(a, b);
}

TEST_F(PointMassTest, KeepsTheNominalWhenNoRolloutIsBetter) {
  // Start at the target: the nominal (hold) is already optimal and must stay close to it.
  SamplingSettings settings;
  settings.num_rollouts = 30;
  settings.rollout_timestep_s = 0.01;
  mj_resetData(model_, data_);
  data_->qpos[0] = 0.6;
  data_->qpos[1] = -0.4;
  mj_forward(model_, data_);
  PredictiveSampling planner(model_, servo_, settings);
  planner.SetCost(&cost_);
  planner.ResetPolicy(servo_.CurrentAction(data_), data_->time);
  planner.Optimize(data_);
  Action a = planner.ActionAt(data_->time);
  EXPECT_NEAR(a[0], 0.6, 0.05);
  EXPECT_NEAR(a[1], -0.4, 0.05);
}

TEST_F(PointMassTest, AbandoningDearRolloutsChoosesTheSamePolicies) {
  SamplingSettings settings;
  settings.num_rollouts = 24;
  settings.rollout_timestep_s = 0.01;
  settings.seed = 7;
  settings.prune_rollouts = false;
  std::vector<double> full, pruned, pruned_single;
  SamplingStats full_stats, pruned_stats;
  const double d_full = Drive(settings, 40, &full, &full_stats);
  settings.prune_rollouts = true;
  EXPECT_EQ(Drive(settings, 40, &pruned, &pruned_stats), d_full);
  EXPECT_EQ(pruned, full);  // every iteration's best cost, bit for bit
  settings.num_threads = 1;
  EXPECT_EQ(Drive(settings, 40, &pruned_single), d_full);
  EXPECT_EQ(pruned_single, full);
  // ... for fewer physics steps.
  EXPECT_EQ(full_stats.pruned_rollouts, 0);
  EXPECT_GT(pruned_stats.pruned_rollouts, 0);
  EXPECT_LT(pruned_stats.rollout_steps, full_stats.rollout_steps);
}

TEST_F(PointMassTest, FewerRolloutsPerIterationCanBeAskedForWithinWhatWasAllocated) {
  SamplingSettings settings;
  settings.num_rollouts = 12;
  settings.rollout_timestep_s = 0.01;
  PredictiveSampling planner(model_, servo_, settings);
  planner.SetCost(&cost_);
  planner.ResetPolicy(servo_.CurrentAction(data_), data_->time);
  planner.Optimize(data_);
  EXPECT_EQ(planner.stats().rollouts, 12);
  planner.SetRolloutCount(4);
  planner.Optimize(data_);
  EXPECT_EQ(planner.stats().rollouts, 16);
  planner.SetRolloutCount(100);  // more than allocated: all of them
  EXPECT_EQ(planner.rollout_count(), 12);
  planner.SetRolloutCount(0);  // at least the nominal
  EXPECT_EQ(planner.rollout_count(), 1);
}

TEST_F(PointMassTest, ACostThatCanBeNegativeIsNeverPruned) {
  // A negative weight makes a rollout's running cost able to fall: abandoning one early could
  // then drop the cheapest, so the planner rolls every one out.
  CostTerm away = cost_.terms()[0];
  away.primary = false;
  away.weight = -0.1;
  cost_.AddTerm(away);
  ASSERT_FALSE(cost_.NonNegative());
  SamplingSettings settings;
  settings.num_rollouts = 12;
  settings.rollout_timestep_s = 0.01;
  SamplingStats stats;
  Drive(settings, 10, nullptr, &stats);
  EXPECT_EQ(stats.pruned_rollouts, 0);
}

}  // namespace
}  // namespace replan
