// `replan run`: one RePLan (or baseline) run of a task, with a progress line per event, a trace
// in the run folder and a final summary.
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "replan/agent/llm_roles.h"
#include "replan/agent/replan_loop.h"
#include "replan/agent/trace.h"
#include "replan/agent/world_executor.h"
#include "replan/bench/task.h"
#include "replan/cli/commands.h"
#include "replan/llm/accounting.h"
#include "replan/llm/cache.h"
#include "replan/llm/factory.h"

namespace {

std::atomic<bool> g_stop{false};

// First Ctrl-C: stop at the next event boundary; a second one ends the process.
void OnInterrupt(int) {
  g_stop = true;
  std::signal(SIGINT, SIG_DFL);
}

struct RunOptions {
  std::string task;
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
    std::string line = fmt::format("  {} ({}) {}", str("role"), str("prompt"),
                                   e.contains("error") ? "bad answer: " + str("error") : "ok");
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
  if (kind.find("verdict") != std::string::npos || kind == "goal_confirmation") {
    return fmt::format("  {}: {} {}", kind, e.value("accept", false) ? "accept" : "REJECT",
                       Shorten(str("reason")));
  }
  if (kind == "image" || kind == "config" || kind == "run_end") return "";
  return kind + (e.contains("reason") ? ": " + str("reason") : "");
}

std::string DefaultRunDir(const RunOptions& o) {
  std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::gmtime(&now));
  return fmt::format("runs/{}-{}-s{}-{}", o.task, o.method, o.seed, stamp);
}

// The value of environment variable `name`, or "".
std::string Env(const std::string& name) {
  const char* v = std::getenv(name.c_str());
  return v ? v : "";
}

}  // namespace

REPLAN_COMMAND(Run) {
  auto o = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand("run", "Run the agent (or a baseline) on a task");
  sub->add_option("--task", o->task, "task id (t1 ... t8) or task file")->required();
  sub->add_option("--method", o->method, "replan|no-verifier|no-perceiver|no-replan|l2r")
      ->capture_default_str();
  sub->add_option("--llm", o->llm, "model spec, e.g. openai:gpt-4o (docs/models.md)")->required();
  sub->add_option("--vlm", o->vlm,
                  "model spec for the calls that carry an image (perceiver, goal check); "
                  "default: --llm");
  sub->add_option("--seed", o->seed, "task seed")->capture_default_str();
  sub->add_option("--out", o->out, "run folder (default runs/<task>-<method>-s<seed>-<time>)");
  sub->add_option("--max-depth", o->max_depth, "recursion depth r")->capture_default_str();
  sub->add_option("--max-replans", o->max_replans, "replans p per failed subtask")
      ->capture_default_str();
  sub->add_option("--max-motion-calls", o->max_motion_calls, "programs per run (0: no limit)")
      ->capture_default_str();
  sub->add_option("--max-model-calls", o->max_model_calls, "model requests per run (0: no limit)")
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
    replan::LoopSettings settings;
    settings.method = replan::ParseMethod(o->method);
    settings.max_depth = o->max_depth;
    settings.max_replans = o->max_replans;
    settings.max_motion_calls = o->max_motion_calls;
    replan::Task task = replan::LoadTask(o->task);

    replan::ChatModelOptions model_options;
    model_options.cache_mode = replan::ParseCacheMode(o->cache);
    model_options.cache_dir = o->cache_dir;
    model_options.ledger = std::make_shared<replan::UsageLedger>();
    if (!o->prices_file.empty()) {
      model_options.prices =
          std::make_shared<replan::PriceTable>(replan::PriceTable::Load(o->prices_file));
    }
    auto model = replan::MakeChatModel(o->llm, model_options);
    std::unique_ptr<replan::ChatModel> vision;
    if (!o->vlm.empty() && o->vlm != o->llm) vision = replan::MakeChatModel(o->vlm, model_options);

    const std::string run_dir = o->out.empty() ? DefaultRunDir(*o) : o->out;
    replan::Trace trace(run_dir);
    for (const char* var : {"OPENAI_API_KEY", "ANTHROPIC_API_KEY"}) trace.AddSecret(Env(var));
    for (const std::string& spec : {o->llm, o->vlm}) {
      if (size_t at = spec.find("key_env="); at != std::string::npos) {
        trace.AddSecret(Env(spec.substr(at + 8, spec.find('&', at) - at - 8)));
      }
    }
    if (!o->quiet) {
      trace.SetObserver([](const nlohmann::json& e) {
        std::string line = ProgressLine(e);
        if (!line.empty()) std::cerr << line << "\n";
      });
    }
    nlohmann::json config = {{"event", "config"},
                             {"task", task.id},
                             {"task_file", task.file},
                             {"instruction", task.instruction},
                             {"method", o->method},
                             {"llm", o->llm},
                             {"vlm", o->vlm.empty() ? o->llm : o->vlm},
                             {"seed", o->seed},
                             {"run_dir", run_dir},
                             {"max_depth", o->max_depth},
                             {"max_replans", o->max_replans},
                             {"max_motion_calls", o->max_motion_calls},
                             {"max_model_calls", o->max_model_calls},
                             {"cache", o->cache},
                             {"image", {o->image_width, o->image_height}},
                             {"mpc_threads", o->threads},
                             {"prompt_dir", replan::PromptDir().string()}};
    trace.Write(replan::WithoutSecrets(config));

    replan::WorldExecutorSettings exec_settings;
    exec_settings.image_width = o->image_width;
    exec_settings.image_height = o->image_height;
    exec_settings.motion.sampling.num_threads = o->threads;
    replan::WorldExecutor executor(task, o->seed, exec_settings);

    replan::RoleContext context(*model, trace, o->max_model_calls, &g_stop);
    if (vision) context.SetVisionModel(*vision);
    std::unique_ptr<replan::LlmPlanner> planner;
    std::unique_ptr<replan::LlmPerceiver> perceiver;
    std::unique_ptr<replan::LlmVerifier> verifier;
    replan::LlmTranslator translator(context);
    if (settings.method != replan::Method::kL2r) {
      planner = std::make_unique<replan::LlmPlanner>(context);
    }
    if (settings.method == replan::Method::kReplan ||
        settings.method == replan::Method::kNoVerifier) {
      perceiver = std::make_unique<replan::LlmPerceiver>(context);
    }
    if (settings.method != replan::Method::kNoVerifier &&
        settings.method != replan::Method::kL2r) {
      verifier = std::make_unique<replan::LlmVerifier>(context);
    }
    replan::ReplanLoop loop(settings, {planner.get(), perceiver.get(), &translator, verifier.get()},
                            executor, context);

    g_stop = false;
    auto previous = std::signal(SIGINT, OnInterrupt);
    replan::RunSummary s = loop.Run(task.instruction);
    std::signal(SIGINT, previous);

    std::cout << fmt::format(
        "task {} seed {} method {}\n"
        "  success (task predicate): {}\n"
        "  success (agent believes): {}\n"
        "{}"
        "  subtasks {}, replans {}, motion calls {}, model calls {}\n"
        "  tokens in {}, out {}, cost {}\n"
        "  wall time {:.1f} s\n"
        "  trace: {}/trace.jsonl\n",
        task.id, o->seed, o->method, s.task_success ? "yes" : "no",
        s.agent_success ? "yes" : "no",
        s.stop_reason.empty() ? "" : "  stopped: " + s.stop_reason + "\n", s.subtasks, s.replans,
        s.motion_calls, s.model_calls, s.input_tokens, s.output_tokens,
        model_options.prices ? fmt::format("${:.4f}", s.cost_usd) : std::string("unknown (no --prices)"),
        s.wall_time_s, run_dir);
    if (s.stop_reason == "interrupted") return 130;
    return s.task_success ? 0 : 1;
  };
}
