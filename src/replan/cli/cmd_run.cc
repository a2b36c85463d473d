// `replan run`: one RePLan (or baseline) run of a task, with a progress line per event, a trace
// in the run folder and a final summary.
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <memory>
#include <mutex>

#include <nlohmann/json.hpp>

#include "replan/agent/llm_roles.h"
#include "replan/agent/replan_loop.h"
#include "replan/agent/trace.h"
#include "replan/agent/world_executor.h"
#include "replan/bench/task.h"
#include "replan/cli/commands.h"
#include "replan/common/build_info.h"
#include "replan/common/error.h"
#include "replan/harness/roles_factory.h"
#include "replan/harness/run_page.h"
#include "replan/llm/accounting.h"
#include "replan/llm/cache.h"
#include "replan/llm/factory.h"
#include "replan/reasoner/knowledge.h"
#include "replan/sim/renderer.h"
#include "replan/sim/video_recorder.h"

namespace {

std::atomic<bool> g_stop{false};

// First Ctrl-C: stop at the next event boundary; a second one ends the process.
void OnInterrupt(int) {
  g_stop = true;
  std::signal(SIGINT, SIG_DFL);
}

struct RunOptions {
  std::string task;
  std::string goal;
  std::string scene;
  std::string knowledge;
  std::string video;
  bool no_video = false;
  double video_fps = 5;
  int variants = 6;
  std::string method = "replan";
  std::string llm;
  std::string vlm;
  uint64_t seed = 0;
  std::string out;
  int max_depth = 2;
  int max_replans = 2;
  int max_motion_calls = 40;
  int max_model_calls = 300;
  std::string cache = "off";
  std::string cache_dir = "llm-cache";
  std::string prices_file;
  int image_width = 1280;
  int image_height = 960;
  int threads = 2;
  bool quiet = false;
};

std::string Shorten(std::string text, size_t max = 100) {
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  return text.size() <= max ? text : text.substr(0, max - 3) + "...";
}

// One line for an event, or "" to print nothing.
std::string ProgressLine(const nlohmann::json& e) {
  const std::string kind = e.value("event", "");
  auto s = [&](const char* k) { return e.contains(k) ? e[k].dump() : std::string("?"); };
  auto str = [&](const char* k) { return e.value(k, std::string()); };
  if (kind == "role_call") {
    // A call that got no answer says what the model client met; one whose answer could not be
    // used says what was wrong with it.
    const std::string outcome =
        !e.contains("error")     ? std::string("ok")
        : e.contains("error_kind") ? fmt::format("no answer ({}): {}", str("error_kind"), str("error"))
                                   : "bad answer: " + str("error");
    std::string line = fmt::format("  {} ({}) {}", str("role"), str("prompt"), outcome);
    if (e.contains("latency_s")) line += fmt::format(", {:.1f} s", e["latency_s"].get<double>());
    return Shorten(line, 140);
  }
  if (kind == "plan") return fmt::format("plan (depth {}) for \"{}\": {}", s("depth"), str("task"), s("subtasks"));
  if (kind == "subtask") return fmt::format("subtask (depth {}): {}", s("depth"), str("subtask"));
  if (kind == "program") {
    return e.value("valid", false) ? "  program ok"
                                   : "  program invalid: " + Shorten(str("errors"), 120);
  }
  if (kind == "motion") return "  motion: " + Shorten(str("summary"), 140);
  if (kind == "replan") return fmt::format("replan {} of \"{}\" (depth {})", s("stage"), str("subtask"), s("depth"));
  if (kind == "questions") return "  questions: " + s("questions");
  if (kind == "consensus") {
    return fmt::format("  consensus ({}/{}): {}", s("agreeing_variants"), s("variants"),
                       Shorten(str("answer")));
  }
  if (kind.find("verdict") != std::string::npos || kind == "goal_confirmation" ||
      kind == "goal_check" || kind == "step_check") {
    const char* verdict = !e.value("accept", false)        ? "REJECT"
                          : e.value("inconclusive", false) ? "inconclusive"
                                                           : "accept";
    return fmt::format("  {}: {} {}", kind, verdict, Shorten(str("reason")));
  }
  if (kind == "model_unreachable") return "stopped: model unreachable: " + str("error");
  if (kind == "image" || kind == "config" || kind == "run_end") return "";
  return kind + (e.contains("reason") ? ": " + str("reason") : "");
}

std::string DefaultRunDir(const RunOptions& o) {
  std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::gmtime(&now));
  return fmt::format("runs/{}-{}-s{}-{}", o.task.empty() ? "goal" : o.task, o.method, o.seed,
                     stamp);
}

// The value of environment variable `name`, or "".
std::string Env(const std::string& name) {
  const char* v = std::getenv(name.c_str());
  return v ? v : "";
}

// A task made of a bare goal in a scene: no randomisation, no mechanisms, no predicate.
replan::Task GoalTask(const std::string& goal, const std::string& scene) {
  replan::Task task;
  task.id = "goal";
  task.file = "(--goal)";
  task.instruction = goal;
  task.scene = std::shared_ptr<const replan::Scene>(replan::Scene::Load(scene));
  return task;
}

// The run as an indented tree: each subtask with its outcome, each replanning stage with the
// perceiver's answers, nested by depth; built from the trace's events.
std::string PlanTree(const std::vector<nlohmann::json>& events) {
  std::string out;
  auto indent = [](int depth, int extra) { return std::string(2 + 4 * depth + extra, ' '); };
  int replan_depth = 0;
  std::string planner_error;  // why the planner's last call gave nothing
  for (const auto& e : events) {
    const std::string kind = e.value("event", "");
    const int depth = e.value("depth", 0);
    if (kind == "role_call" && e.value("role", "") == "planner") planner_error = e.value("error", "");
    if (kind == "subtask") {
      out += indent(depth, 0) + "- " + e.value("subtask", "") + "\n";
    } else if (kind == "motion") {
      const bool ok = e.contains("result") && e["result"].value("success", false);
      out += indent(depth, 2) + (ok ? "done: " : "FAILED: ") + Shorten(e.value("summary", ""), 110) + "\n";
    } else if (kind == "program" && !e.value("valid", true)) {
      out += indent(depth, 2) + "no program: " + Shorten(e.value("errors", ""), 110) + "\n";
    } else if (kind == "replan") {
      replan_depth = depth;
      out += indent(depth, 2) + fmt::format("replan {} of \"{}\":\n", e.value("stage", 0),
                                            Shorten(e.value("subtask", ""), 80));
    } else if (kind == "consensus") {
      out += indent(replan_depth, 4) + fmt::format("{} -> {} ({}/{} views)\n", e.value("question", ""),
                                                   Shorten(e.value("answer", ""), 90),
                                                   e.value("agreeing_variants", 0), e.value("variants", 0));
    } else if (kind == "goal_confirmation") {
      out += fmt::format("  goal {}: {}\n", e.value("accept", false) ? "confirmed" : "NOT confirmed",
                         Shorten(e.value("reason", ""), 110));
    } else if (kind == "no_plan") {
      out += indent(depth, 0) + "- no plan for \"" + Shorten(e.value("task", ""), 80) + "\"\n";
      if (!planner_error.empty()) out += indent(depth, 2) + "planner: " + planner_error + "\n";
    }
  }
  return out;
}

}  // namespace

REPLAN_COMMAND(Run) {
  auto o = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand(
      "run", "Run the agent (or a baseline) on a task, or on a goal in a scene; offline (no model) "
             "unless --llm names a model");
  sub->add_option("--task", o->task, "task id (a file of tasks/rc) or task file");
  sub->add_option("--goal", o->goal, "an instruction to run instead of a task's (needs --scene)");
  sub->add_option("--scene", o->scene, "the scene for --goal (a folder of scenes/ or a path)");
  sub->add_option("--method", o->method, "replan|no-verifier|no-perceiver|no-replan|l2r")
      ->capture_default_str();
  sub->add_option("--llm", o->llm,
                  "model spec, e.g. openai:gpt-4o (docs/models.md); empty or 'offline': the "
                  "offline reasoner");
  sub->add_option("--vlm", o->vlm,
                  "model spec for the calls that carry an image (perceiver, goal check); "
                  "default: --llm");
  sub->add_option("--knowledge", o->knowledge,
                  "the offline reasoner's knowledge folder (default: src/replan/reasoner/knowledge)");
  sub->add_option("--variants", o->variants,
                  "K: worded questions (llm) or perturbed views (offline) per perceiver question")
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "task seed")->capture_default_str();
  sub->add_option("--out", o->out, "run folder (default runs/<task>-<method>-s<seed>-<time>)");
  sub->add_option("--video", o->video,
                  "where to record the run as MP4 (scene camera, 640 x 480; default: run.mp4 in the "
                  "run folder)");
  sub->add_flag("--no-video", o->no_video, "record no video");
  sub->add_option("--video-fps", o->video_fps,
                  "frames per simulated second of the video (at most one per control step)")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 1000.0));
  sub->add_option("--max-depth", o->max_depth, "recursion depth r")->capture_default_str();
  sub->add_option("--max-replans", o->max_replans, "replans p per failed subtask")
      ->capture_default_str();
  sub->add_option("--max-motion-calls", o->max_motion_calls, "programs per run (0: no limit)")
      ->capture_default_str();
  sub->add_option("--max-model-calls", o->max_model_calls,
                  "role requests per run, model or offline (0: no limit)")
      ->capture_default_str();
  sub->add_option("--cache", o->cache, "off|read-write|replay")->capture_default_str();
  sub->add_option("--cache-dir", o->cache_dir, "directory of cache files")->capture_default_str();
  sub->add_option("--prices", o->prices_file, "price table (YAML) to report the cost");
  sub->add_option("--image-width", o->image_width, "perceiver image width, px")->capture_default_str();
  sub->add_option("--image-height", o->image_height, "perceiver image height, px")
      ->capture_default_str();
  sub->add_option("--threads", o->threads, "MPC rollout threads")->capture_default_str();
  sub->add_flag("--quiet", o->quiet, "no progress lines");
  return [o]() -> int {
    if (o->task.empty() == o->goal.empty()) {
      throw replan::InputError("give either --task (a task id or file) or --goal TEXT with --scene NAME");
    }
    if (!o->goal.empty() && o->scene.empty()) {
      throw replan::InputError("--goal needs --scene (a folder of scenes/ or a scene path)");
    }
    if (!o->task.empty() && !o->scene.empty()) {
      throw replan::InputError("--scene goes with --goal; a task names its own scene");
    }
    replan::LoopSettings settings;
    settings.method = replan::ParseMethod(o->method);
    settings.max_depth = o->max_depth;
    settings.max_replans = o->max_replans;
    settings.max_motion_calls = o->max_motion_calls;
    const bool judged = !o->task.empty();  // a task file has a success predicate
    replan::Task task = judged ? replan::LoadTask(o->task) : GoalTask(o->goal, o->scene);
    const bool offline = o->llm.empty() || o->llm == "offline";

    replan::ChatModelOptions model_options;
    std::unique_ptr<replan::ChatModel> model, vision;
    if (!offline) {
      model_options.cache_mode = replan::ParseCacheMode(o->cache);
      model_options.cache_dir = o->cache_dir;
      model_options.ledger = std::make_shared<replan::UsageLedger>();
      model_options.stop = &g_stop;  // a Ctrl-C also ends a model call under way
      if (!o->quiet) {
        // A failed HTTP attempt is shown as it happens, so a run waiting on a slow or broken
        // server says so instead of printing nothing.
        // Attempts of the perceiver's parallel calls end on several threads at once.
        auto print_mutex = std::make_shared<std::mutex>();
        model_options.observer = [print_mutex](const replan::AttemptRecord& r) {
          if (r.error.empty()) return;
          std::lock_guard<std::mutex> lock(*print_mutex);
          std::cerr << "\r" << Shorten(fmt::format("    model attempt {} ({}) failed: {}{}", r.attempt,
                                                   r.tag, r.error,
                                                   r.wait_s > 0 ? fmt::format("; retrying in {:.1f} s", r.wait_s)
                                                                : std::string()),
                                       200)
                    << "\n";
        };
      }
      if (!o->prices_file.empty()) {
        model_options.prices =
            std::make_shared<replan::PriceTable>(replan::PriceTable::Load(o->prices_file));
      }
      model = replan::MakeChatModel(o->llm, model_options);
      if (!o->vlm.empty() && o->vlm != o->llm) vision = replan::MakeChatModel(o->vlm, model_options);
    }

    const std::string run_dir = o->out.empty() ? DefaultRunDir(*o) : o->out;
    replan::Trace trace(run_dir);
    for (const char* var : {"OPENAI_API_KEY", "ANTHROPIC_API_KEY"}) trace.AddSecret(Env(var));
    for (const std::string& spec : {o->llm, o->vlm}) {
      if (size_t at = spec.find("key_env="); at != std::string::npos) {
        trace.AddSecret(Env(spec.substr(at + 8, spec.find('&', at) - at - 8)));
      }
    }
    std::vector<nlohmann::json> events;
    trace.SetObserver([&events, quiet = o->quiet](const nlohmann::json& e) {
      events.push_back(e);
      if (quiet) return;
      std::string line = ProgressLine(e);
      if (!line.empty()) std::cerr << "\r" << line << "\n";
    });
    nlohmann::json config = {{"event", "config"},
                             {"commit", replan::BuildCommit()},
                             {"task", task.id},
                             {"task_file", task.file},
                             {"scene", task.scene->name()},
                             {"instruction", task.instruction},
                             {"method", o->method},
                             {"backend", offline ? "offline" : "llm"},
                             {"llm", offline ? "offline" : o->llm},
                             {"vlm", offline ? "offline" : (o->vlm.empty() ? o->llm : o->vlm)},
                             {"seed", o->seed},
                             {"run_dir", run_dir},
                             {"max_depth", o->max_depth},
                             {"max_replans", o->max_replans},
                             {"max_motion_calls", o->max_motion_calls},
                             {"max_model_calls", o->max_model_calls},
                             {"variants", o->variants},
                             {"cache", o->cache},
                             {"image", {o->image_width, o->image_height}},
                             {"mpc_threads", o->threads}};
    if (offline) {
      config["knowledge_dir"] =
          o->knowledge.empty() ? replan::reasoner::KnowledgeBase::DefaultDir().string() : o->knowledge;
    } else {
      config["prompt_dir"] = replan::PromptDir().string();
    }
    trace.Write(replan::WithoutSecrets(config));

    replan::WorldExecutorSettings exec_settings;
    exec_settings.image_width = o->image_width;
    exec_settings.image_height = o->image_height;
    exec_settings.motion.sampling.num_threads = o->threads;
    replan::WorldExecutor executor(task, o->seed, exec_settings);
    if (!o->quiet) {
      executor.SetProgress([](const replan::MotionProgress& p) {
        if (p.step % 10 != 0) return;
        std::cerr << fmt::format("\r    {} attempt {} step {:4d}  primary {:7.4f}  sim/real {:4.2f} ",
                                 p.retracting ? "retract" : "program", p.attempt, p.step,
                                 p.primary_cost, p.realtime_factor)
                  << std::flush;
      });
    }
    // The video: a few frames per simulated second, so its cost stays a small part of the run.
    std::unique_ptr<replan::VideoRecorder> video;
    const std::string video_path =
        o->no_video ? "" : (o->video.empty() ? (std::filesystem::path(run_dir) / "run.mp4").string() : o->video);
    if (!video_path.empty()) {
      const double control_dt =
          exec_settings.motion.physics_steps_per_control * executor.world().model()->opt.timestep;
      try {
        video = std::make_unique<replan::VideoRecorder>(executor.world(), video_path,
                                                        task.scene->scene_camera(), control_dt, o->video_fps);
      } catch (const std::exception& e) {
        if (!o->video.empty()) throw;  // asked for by name: a failure is an error
        std::cerr << "warning: no video (" << e.what() << "); --no-video silences this\n";
      }
      if (video) executor.SetFrame([&video](const replan::World& w) { video->OnControlStep(w); });
    }

    replan::RunContext run(trace, o->max_model_calls, &g_stop);
    replan::RoleOptions role_options;
    role_options.backend = offline ? replan::Backend::kOffline : replan::Backend::kLlm;
    role_options.method = settings.method;
    role_options.model = model.get();
    role_options.vision = vision.get();
    role_options.objects = executor.Objects();
    role_options.knowledge_dir = o->knowledge;
    role_options.perceiver_variants = o->variants;
    std::unique_ptr<replan::RoleSet> roles = replan::MakeRoles(role_options, run);
    replan::ReplanLoop loop(settings, roles->roles(), executor, run);

    g_stop = false;
    auto previous = std::signal(SIGINT, OnInterrupt);
    replan::RunSummary s = loop.Run(task.instruction);
    std::signal(SIGINT, previous);
    // The harness judges by the task's predicate; a bare goal has only the agent's verdict.
    s.task_success = judged ? executor.TaskSucceeded() : s.agent_success;
    trace.Write({{"event", "task_result"},
                 {"task_success", s.task_success},
                 {"judged_by", judged ? "task predicate" : "the agent's own verdict"}});
    if (video) {
      video->Close();
      trace.Write({{"event", "video"},
                   {"file", std::filesystem::path(video_path).filename().string()},
                   {"frames", video->frames()},
                   {"fps", video->fps()},
                   {"render_s", video->render_s()},
                   {"share_of_wall", s.wall_time_s > 0 ? video->render_s() / s.wall_time_s : 0.0}});
    }
    const std::filesystem::path page = replan::WriteRunPage(run_dir);

    std::cout << "plan tree:\n  goal: " << task.instruction << "\n" << PlanTree(events);
    std::cout << fmt::format(
        "{} seed {} method {} ({})\n"
        "  success ({}): {}\n"
        "  success (agent believes): {}\n"
        "{}"
        "  subtasks {}, replans {}, motion calls {}, {} calls {}\n"
        "{}"
        "  wall time {:.1f} s\n"
        "  trace: {}/trace.jsonl\n"
        "  page: {}\n"
        "{}",
        judged ? "task " + task.id : "goal", o->seed, o->method, offline ? "offline" : o->llm,
        judged ? "task predicate" : "no task file: the agent's own verdict",
        s.task_success ? "yes" : "no", s.agent_success ? "yes" : "no",
        s.stop_reason.empty() ? ""
                              : "  stopped: " + s.stop_reason +
                                    (s.model_error.empty() ? "" : " (last error: " + s.model_error + ")") +
                                    "\n",
        s.subtasks, s.replans,
        s.motion_calls, offline ? "role" : "model", s.model_calls,
        offline ? ""
                : fmt::format("  tokens in {}, out {}, cost {}\n", s.input_tokens, s.output_tokens,
                              model_options.prices ? fmt::format("${:.4f}", s.cost_usd)
                                                   : std::string("unknown (no --prices)")),
        s.wall_time_s, run_dir, page.string(), video ? "  video: " + video_path + "\n" : "");
    if (s.stop_reason == "interrupted") return 130;
    if (s.stop_reason == replan::kModelUnreachable) return 4;
    return s.task_success ? 0 : 1;
  };
}
