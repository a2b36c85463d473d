// Measures, in one run on one scene: raw mj_step throughput per thread, the MPC's rollout
// throughput (physics steps per second inside the planner) with 1 and 2 threads, the same with
// resting objects frozen in the rollouts (SamplingSettings::freeze_resting_objects), and the
// ratios.
//
//   ./build/mpc_throughput [--scene cabinet] [--seconds 3]
//
// Raw stepping uses the planner's own model (same rollout timestep) and restarts from the same
// state every horizon, so both sides simulate the same contacts.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "replan/control/carry/carry.h"
#include "replan/control/cost.h"
#include "replan/control/predictive_sampling.h"
#include "replan/sim/scene.h"
#include "replan/sim/world.h"

namespace {

using Clock = std::chrono::steady_clock;

// Steps per second per thread of plain mj_step on `threads` threads, each with its own mjData.
double RawStepRate(const mjModel* m, const mjData* start, int steps_per_rollout, int threads,
                   double seconds) {
  std::vector<double> rates(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      mjData* d = mj_makeData(m);
      long steps = 0;
      auto begin = Clock::now();
      double elapsed = 0;
      while (elapsed < seconds) {
        replan::CopyDynamicState(m, start, d);
        for (int s = 0; s < steps_per_rollout; ++s) mj_step(m, d);
        steps += steps_per_rollout;
        elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
      }
      rates[t] = steps / elapsed;
      mj_deleteData(d);
    });
  }
  for (auto& th : pool) th.join();
  double total = 0;
  for (double r : rates) total += r;
  return total;
}

// Physics steps per second inside PredictiveSampling::Optimize with `threads` threads.
double PlannerStepRate(const replan::Scene& scene, const replan::World& world,
                       const replan::Cost& cost, const replan::HandMode& hand, int threads,
                       double seconds, bool freeze = false) {
  replan::SamplingSettings settings;
  settings.num_threads = threads;
  settings.freeze_resting_objects = freeze;
  replan::PredictiveSampling planner(scene.model(), world.controller(), settings);
  planner.servo().SetGrasp(hand);
  planner.SetCost(&cost);
  planner.ResetPolicy(world.controller().CurrentAction(world.data()), world.data()->time);
  planner.Optimize(world.data());  // warm up
  auto begin = Clock::now();
  long steps0 = planner.stats().rollout_steps;
  double elapsed = 0;
  while (elapsed < seconds) {
    planner.Optimize(world.data());
    elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
  }
  return (planner.stats().rollout_steps - steps0) / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_name = "cabinet";
  double seconds = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scene")) scene_name = argv[i + 1];
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
  }
  auto scene = replan::Scene::Load(scene_name);
  replan::World world(*scene);
  // A representative program: reach for the first grasp-frame part, else the first object.
  std::string target = scene->objects().front().name;
  for (const auto& o : scene->objects()) {
    for (const auto& p : o.parts) {
      if (p.grasp_frame && target == scene->objects().front().name) target = p.name;
    }
  }
  replan::RewardProgram program;
  replan::RewardTerm term;
  term.kind = replan::TermKind::kMinimizeDistance;
  term.a = "palm";
  term.b = target;
  term.primary = true;
  program.terms.push_back(term);
  program.primary_index = 0;
  replan::Cost cost = replan::Cost::Compile(program, *scene, world.data());
  // The hand as the program holds it, without the carry's stages.
  const replan::HandMode hand =
      replan::CarryPlan(cost, *scene, world.data(), {}, /*shape=*/false).grasp();

  replan::SamplingSettings defaults;
  mjModel* planning_model = mj_copyModel(nullptr, scene->model());
  planning_model->opt.timestep = defaults.rollout_timestep_s;
  const int steps = static_cast<int>(std::lround(defaults.horizon_s / defaults.rollout_timestep_s));

  std::printf("scene %s, rollout timestep %.3f s, %d steps per rollout, %d rollouts, %.0f s per cell\n",
              scene_name.c_str(), defaults.rollout_timestep_s, steps, defaults.num_rollouts, seconds);
  double raw1 = RawStepRate(planning_model, world.data(), steps, 1, seconds);
  double plan1 = PlannerStepRate(*scene, world, cost, hand, 1, seconds);
  double raw2 = RawStepRate(planning_model, world.data(), steps, 2, seconds);
  double plan2 = PlannerStepRate(*scene, world, cost, hand, 2, seconds);
  double frozen1 = PlannerStepRate(*scene, world, cost, hand, 1, seconds, true);
  double frozen2 = PlannerStepRate(*scene, world, cost, hand, 2, seconds, true);
  std::printf("%-28s %14s %14s\n", "", "1 thread", "2 threads");
  std::printf("%-28s %14.0f %14.0f\n", "raw mj_step (steps/s)", raw1, raw2);
  std::printf("%-28s %14.0f %14.0f\n", "planner rollouts (steps/s)", plan1, plan2);
  std::printf("%-28s %14.3f %14.3f   (goal >= 0.85)\n", "planner / raw", plan1 / raw1, plan2 / raw2);
  std::printf("%-28s %14s %14.3f   (goal >= 1.8)\n", "planner 2-thread scaling", "", plan2 / plan1);
  std::printf("%-28s %14.1f %14.1f\n", "us per raw step per thread", 1e6 / raw1, 2e6 / raw2);
  std::printf("%-28s %14.0f %14.0f\n", "frozen resting (steps/s)", frozen1, frozen2);
  std::printf("%-28s %14.3f %14.3f\n", "frozen / planner", frozen1 / plan1, frozen2 / plan2);
  mj_deleteModel(planning_model);
  return 0;
}
