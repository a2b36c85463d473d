// `replan motion`: run one reward program in a scene and print the MotionResult.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/bench/motion_world.h"
#include "replan/cli/commands.h"
#include "replan/common/error.h"
#include "replan/common/jsonl.h"
#include "replan/control/motion_controller.h"
#include "replan/control/motion_settings_text.h"
#include "replan/control/motion_json.h"
#include "replan/sim/renderer.h"
#include "replan/sim/scene.h"
#include "replan/sim/video_recorder.h"
#include "replan/sim/world.h"

namespace {

struct MotionOptions {
  std::string scene = "cabinet";
  std::string task;
  std::vector<std::string> programs;
  std::vector<std::string> program_files;
  uint64_t seed = 0;
  std::string video;
  std::string camera;
  std::string trace;
  bool json = false;
  bool quiet = false;
  bool keep_going = false;
  bool realtime = false;
  int threads = 2;
  int rollouts = 60;
  std::string spline = "linear";
  double rollout_timestep_s = 0;
  std::vector<std::string> assignments;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw replan::InputError("cannot read program file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

REPLAN_COMMAND(Motion) {
  auto opts = std::make_shared<MotionOptions>();
  auto* sub = app.add_subcommand("motion", "Run one reward program in a scene with the MPC");
  sub->add_option("--scene", opts->scene, "scene package name or path")->capture_default_str();
  sub->add_option("--program", opts->programs,
                  "reward program text; repeat to run programs one after another");
  sub->add_option("--program-file", opts->program_files, "file holding a reward program; repeatable");
  sub->add_option("--task", opts->task,
                  "start from this task's initial state for --seed (an id of `replan tasks`, or a path); "
                  "its scene replaces --scene");
  sub->add_option("--seed", opts->seed, "MPC noise seed (and the task's seed)")->capture_default_str();
  sub->add_option("--video", opts->video, "record the run as MP4 to this path");
  sub->add_option("--camera", opts->camera, "camera for --video (default: the scene camera)");
  sub->add_option("--trace", opts->trace,
                  "write one JSON line per control step to this path: servo target, palm, arm "
                  "joints as fractions of their range, movable objects and whether each is held, "
                  "articulation values");
  sub->add_option("--threads", opts->threads, "rollout threads")->capture_default_str();
  sub->add_option("--rollouts", opts->rollouts, "rollouts per planning iteration")->capture_default_str();
  sub->add_option("--spline", opts->spline, "zero|linear|cubic")->capture_default_str();
  sub->add_option("--rollout-timestep", opts->rollout_timestep_s,
                  "physics step inside rollouts, s (default: the MPC's setting)");
  sub->add_flag("--realtime", opts->realtime,
                "plan on threads of its own while the World advances at wall-clock rate, and report "
                "how far planning lagged (default: lock-step, the same result per seed)");
  sub->add_option("--set", opts->assignments,
                  "KEY=VALUE: any motion setting (`motion_settings --keys` lists them); repeatable, "
                  "applied after the options above");
  sub->add_flag("--json", opts->json, "print the result as JSON");
  sub->add_flag("--quiet", opts->quiet, "no progress line");
  sub->add_flag("--keep-going", opts->keep_going,
                "run every program even after one fails (each from the state the last left)");
  return [opts]() -> int {
    std::vector<std::string> texts = opts->programs;
    for (const auto& path : opts->program_files) texts.push_back(ReadFile(path));
    if (texts.empty()) throw replan::InputError("give a program with --program or --program-file");
    std::shared_ptr<const replan::Scene> scene;
    std::optional<replan::Task> task;
    if (!opts->task.empty()) {
      task = replan::LoadTask(opts->task);
      scene = task->scene;
    } else {
      scene = replan::Scene::Load(opts->scene);
    }
    replan::MotionSettings settings;
    settings.sampling.seed = opts->seed;
    settings.sampling.num_threads = opts->threads;
    settings.sampling.num_rollouts = opts->rollouts;
    settings.sampling.spline = replan::ParseSplineKind(opts->spline);
    settings.realtime = opts->realtime;
    if (opts->rollout_timestep_s > 0) settings.sampling.rollout_timestep_s = opts->rollout_timestep_s;
    for (const auto& assignment : opts->assignments) replan::ApplyMotionSetting(settings, assignment);
    std::unique_ptr<replan::MotionWorld> setup =
        task ? std::make_unique<replan::MotionWorld>(*task, opts->seed, settings)
             : std::make_unique<replan::MotionWorld>(scene, settings);
    replan::World& world = setup->world();
    replan::MotionController& controller = setup->controller();
    replan::ProgressFn progress;
    if (!opts->quiet) {
      progress = [](const replan::MotionProgress& p) {
        if (p.step % 5 != 0) return;
        std::cerr << fmt::format("\r{} attempt {} step {:4d}  primary cost {:8.4f}  total {:8.4f}  "
                                 "sim/real {:4.2f}   ",
                                 p.retracting ? "retract" : "program", p.attempt, p.step,
                                 p.primary_cost, p.total_cost, p.realtime_factor)
                  << std::flush;
      };
    }
    // Video: one frame per control step (15 ms of simulated time by default).
    std::unique_ptr<replan::VideoRecorder> video;
    replan::FrameFn frame;
    if (!opts->video.empty()) {
      const std::string camera = opts->camera.empty() ? scene->scene_camera() : opts->camera;
      video = std::make_unique<replan::VideoRecorder>(
          world, opts->video, camera, settings.physics_steps_per_control * world.model()->opt.timestep, 0);
      frame = [&video](const replan::World& w) { video->OnControlStep(w); };
    }
    std::unique_ptr<replan::JsonlWriter> trace;
    if (!opts->trace.empty()) {
      try {
        trace = std::make_unique<replan::JsonlWriter>(opts->trace);
      } catch (const std::runtime_error& e) {
        throw replan::InputError(std::string("--trace: ") + e.what());
      }
    }
    bool all_ok = true;
    nlohmann::json results = nlohmann::json::array();
    for (size_t i = 0; i < texts.size() && (all_ok || opts->keep_going); ++i) {
      replan::FrameFn each = frame;
      if (trace) {
        each = [&, i, step = 0](const replan::World& w) mutable {
          if (frame) frame(w);
          // One whole line per write: an interrupted run keeps what it traced.
          trace->Write(replan::MotionTraceLine(w, i, ++step));
        };
      }
      replan::MotionResult result = controller.Run(texts[i], progress, each);
      if (!opts->quiet) std::cerr << "\n";
      if (opts->json) {
        results.push_back(replan::ToJson(result));
      } else {
        if (texts.size() > 1) std::cout << "program " << i + 1 << ": ";
        std::cout << replan::Summary(result);
      }
      all_ok = all_ok && result.success;
    }
    if (video) {
      video->Close();
      std::cerr << "video: " << opts->video << " (" << video->frames() << " frames)\n";
    }
    if (opts->json) {
      std::cout << replan::DumpJson(results.size() == 1 ? results[0] : results, 2) << "\n";
    }
    if (const replan::TaskInstance* instance = setup->instance()) {
      std::unique_ptr<replan::Renderer> renderer;
      if (task->success.needs_renderer()) renderer = std::make_unique<replan::Renderer>(world.model(), 640, 480);
      const bool done = instance->Succeeded(renderer.get());
      std::cout << "task " << task->id << " success predicate: " << (done ? "true" : "false") << "\n";
    }
    return all_ok ? 0 : 1;
  };
}
