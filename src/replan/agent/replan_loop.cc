#include "replan/agent/replan_loop.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "replan/common/error.h"
#include "replan/control/motion_json.h"

namespace replan {

using nlohmann::json;

namespace {

struct MethodEntry {
  Method method;
  const char* name;
};
constexpr MethodEntry kMethods[] = {{Method::kReplan, "replan"},
                                    {Method::kNoVerifier, "no-verifier"},
                                    {Method::kNoPerceiver, "no-perceiver"},
                                    {Method::kNoReplan, "no-replan"},
                                    {Method::kL2r, "l2r"}};

std::vector<std::string> ValidNames(const ProgramNames& names) {
  std::vector<std::string> all = names.points;
  all.insert(all.end(), names.articulations.begin(), names.articulations.end());
  all.insert(all.end(), names.objects.begin(), names.objects.end());
  return all;
}

}  // namespace

const char* MethodName(Method method) {
  for (const auto& m : kMethods) {
    if (m.method == method) return m.name;
  }
  return "?";
}

Method ParseMethod(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& m : kMethods) {
    if (name == m.name) return m.method;
    names.push_back(m.name);
  }
  throw InputError(fmt::format("unknown method '{}'; valid methods: {}", name,
                               fmt::join(names, ", ")));
}

std::string SummarizeMotion(const MotionResult& result) {
  std::string out = fmt::format("{} after {} attempt{}, {} steps", MotionReasonName(result.reason),
                                result.attempts, result.attempts == 1 ? "" : "s",
                                result.control_steps);
  for (const auto& t : result.terms) {
    if (!t.primary) continue;
    out += fmt::format("; primary {} cost {:.3f} -> {:.3f}", t.label, t.start_cost, t.end_cost);
    if (result.undone_by_retract()) {
      out += fmt::format(", {:.3f} once the arm withdrew", t.after_retract_cost);
    }
  }
  if (!result.touched.empty()) out += fmt::format("; touched {}", fmt::join(result.touched, ", "));
  if (!result.detail.empty()) out += "; " + result.detail;
  return out;
}

json ToJson(const RunSummary& s) {
  json roles = json::object();
  for (const auto& [name, r] : s.roles) {
    roles[name] = {{"calls", r.calls},
                   {"failures", r.failures},
                   {"input_tokens", r.input_tokens},
                   {"output_tokens", r.output_tokens},
                   {"cost_usd", r.cost_usd},
                   {"latency_s", r.latency_s}};
  }
  json j = {{"task_success", s.task_success}, {"agent_success", s.agent_success},
          {"stop_reason", s.stop_reason},   {"subtasks", s.subtasks},
          {"replans", s.replans},           {"motion_calls", s.motion_calls},
          {"model_calls", s.model_calls},   {"input_tokens", s.input_tokens},
          {"output_tokens", s.output_tokens}, {"cost_usd", s.cost_usd},
          {"wall_time_s", s.wall_time_s},   {"motion_time_s", s.motion_time_s},
          {"observe_time_s", s.observe_time_s}, {"roles", roles}};
  if (!s.model_error.empty()) j["model_error"] = s.model_error;
  return j;
}

ReplanLoop::ReplanLoop(LoopSettings settings, Roles roles, Executor& executor,
                       RunContext& context)
    : settings_(settings), roles_(roles), executor_(executor), context_(context) {
  auto need = [&](bool present, const char* role) {
    if (!present) {
      throw std::invalid_argument(fmt::format("method {} needs a {}", MethodName(settings_.method),
                                              role));
    }
  };
  need(roles_.translator != nullptr, "translator");
  if (Enabled(Role::kPlanner)) need(roles_.planner != nullptr, "planner");
  if (Enabled(Role::kPerceiver)) need(roles_.perceiver != nullptr, "perceiver");
  if (Enabled(Role::kVerifier)) need(roles_.verifier != nullptr, "verifier");
}

bool MethodUses(Method m, Role role) {
  if (m == Method::kL2r) return role == Role::kTranslator;
  if (role == Role::kVerifier) return m != Method::kNoVerifier;
  // The perceiver answers the planner's questions, which only replanning asks.
  if (role == Role::kPerceiver) return m == Method::kReplan || m == Method::kNoVerifier;
  return true;
}

Observation ReplanLoop::Look(const std::string& why, bool motion_end) {
  ObservationRequest request;
  if (Enabled(Role::kPerceiver)) request = Merge(request, roles_.perceiver->Wants());
  if (Enabled(Role::kVerifier)) request = Merge(request, roles_.verifier->Wants());
  request.motion_end = request.motion_end && motion_end;
  const auto start = std::chrono::steady_clock::now();
  Observation observation = executor_.Observe(request);
  observe_time_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json event = {{"event", "image"},
                {"file", context_.trace().WriteImage(observation.Png(), "scene")},
                {"why", why}};
  if (const std::string end = observation.MotionEndPng(); !end.empty()) {
    event["motion_end_file"] = context_.trace().WriteImage(end, "motion_end");
  }
  Event(std::move(event));
  return observation;
}

void ReplanLoop::Event(json event) {
  context_.trace().Write(std::move(event));
  context_.CheckStop();  // a stop takes effect at the next event boundary
}

RunSummary ReplanLoop::Run(const std::string& goal) {
  const auto start = std::chrono::steady_clock::now();
  knowledge_ = Knowledge{};
  knowledge_.goal = goal;
  knowledge_.objects = executor_.Objects();
  names_ = executor_.Names();
  subtasks_ = replans_ = motion_calls_ = 0;
  goal_confirmed_ = false;
  motion_time_s_ = observe_time_s_ = 0;
  RunSummary summary;
  bool solved = false;
  try {
    Event({{"event", "run_start"},
           {"goal", goal},
           {"method", MethodName(settings_.method)},
           {"max_depth", settings_.max_depth},
           {"max_replans", settings_.max_replans},
           {"max_motion_calls", settings_.max_motion_calls},
           {"max_model_calls", context_.max_role_calls()}});
    if (settings_.method == Method::kL2r) {
      solved = SolveL2r(goal);
      summary.agent_success = solved;
    } else {
      if (Enabled(Role::kPerceiver)) {
        const Observation observation = Look("start");
        knowledge_.seen_objects = roles_.perceiver->ListObjects(observation);
        knowledge_.scene_facts = roles_.perceiver->Facts(observation);
        Event({{"event", "objects_seen"}, {"objects", knowledge_.seen_objects},
               {"facts", knowledge_.scene_facts}});
      }
      solved = Solve(goal, 0);
      summary.agent_success = solved;
      if (solved && Enabled(Role::kVerifier)) {
        summary.agent_success = goal_confirmed_ || ConfirmGoal(goal);
        // A plan that ran to its end without making the goal true (the object was not in
        // the first place looked) is a failure of the goal itself: diagnose and replan it.
        for (int stage = 1; !summary.agent_success && settings_.method != Method::kNoReplan &&
                            stage <= settings_.max_replans && settings_.max_depth > 0;
             ++stage) {
          ++replans_;
          Event({{"event", "replan"}, {"subtask", goal}, {"depth", 0}, {"stage", stage}});
          if (Enabled(Role::kPerceiver)) Diagnose(goal, 0);
          if (!Solve(goal, 1)) break;
          summary.agent_success = goal_confirmed_ || ConfirmGoal(goal);
        }
      }
    }
  } catch (const LoopStopped& e) {
    summary.stop_reason = e.what();
    summary.model_error = e.detail();
    summary.agent_success = false;
    const char* kind = summary.stop_reason == "interrupted"       ? "interrupted"
                       : summary.stop_reason == kModelUnreachable ? "model_unreachable"
                                                                  : "limit_reached";
    json event = {{"event", kind}, {"reason", summary.stop_reason}};
    if (!summary.model_error.empty()) event["error"] = summary.model_error;
    context_.trace().Write(std::move(event));
  }
  summary.subtasks = subtasks_;
  summary.replans = replans_;
  summary.motion_calls = motion_calls_;
  summary.motion_time_s = motion_time_s_;
  summary.observe_time_s = observe_time_s_;
  summary.model_calls = context_.role_calls();
  summary.roles = context_.stats();
  for (const auto& [name, r] : summary.roles) {
    summary.input_tokens += r.input_tokens;
    summary.output_tokens += r.output_tokens;
    summary.cost_usd += r.cost_usd;
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.knowledge = knowledge_;
  json end = ToJson(summary);
  end.erase("task_success");  // not the loop's to know; the harness records its judgement
  end["event"] = "run_end";
  context_.trace().Write(std::move(end));
  return summary;
}

bool ReplanLoop::ConfirmGoal(const std::string& goal) {
  const Observation observation = Look("confirm goal");
  Verdict v = roles_.verifier->ConfirmGoal(goal, observation);
  Event({{"event", "goal_confirmation"}, {"accept", v.accept}, {"reason", v.reason}});
  if (!v.accept) {
    knowledge_.notes.push_back(
        fmt::format("the plan ran to its end but the goal is not seen achieved: {}", v.reason));
  }
  return v.accept;
}

bool ReplanLoop::GoalReachedEarly(const std::string& task, const std::string& subtask) {
  if (!settings_.check_goal_early || task != knowledge_.goal || !Enabled(Role::kVerifier) ||
      !roles_.verifier->ConfirmsGoalEarly()) {
    return false;
  }
  const Observation observation = Look("check goal after " + subtask);
  Verdict v = roles_.verifier->ConfirmGoalEarly(task, observation);
  Event({{"event", "goal_check"}, {"after", subtask}, {"accept", v.accept}, {"reason", v.reason}});
  goal_confirmed_ = v.accept;
  return v.accept;
}

bool ReplanLoop::AlreadyDone(const std::string& task) {
  if (!Enabled(Role::kVerifier) || !roles_.verifier->ConfirmsGoalEarly()) return false;
  const Observation observation = Look("check done " + task);
  Verdict v = roles_.verifier->ConfirmGoalEarly(task, observation);
  Event({{"event", "step_check"}, {"task", task}, {"accept", v.accept}, {"reason", v.reason}});
  return v.accept;
}

bool ReplanLoop::SolveL2r(const std::string& goal) {
  // No valid names: the baseline's program is taken as written, without grounding.
  TranslatorInput input{goal, goal, knowledge_.objects, "", "", {}, {}, ""};
  std::string text = roles_.translator->Program(input);
  ParseResult parsed = ParseRewardProgram(text, names_);
  Event({{"event", "program"}, {"subtask", goal}, {"valid", parsed.ok()},
         {"errors", parsed.ok() ? "" : FormatProgramErrors(parsed.errors())}});
  ++subtasks_;
  if (!parsed.ok()) return false;
  if (settings_.max_motion_calls > 0 && motion_calls_ >= settings_.max_motion_calls) {
    throw LoopStopped("motion call limit");
  }
  ++motion_calls_;
  MotionResult result = executor_.Execute(parsed.program());
  motion_time_s_ += result.wall_time_s;
  knowledge_.attempts.push_back({goal, 0, result.success, SummarizeMotion(result), text});
  Event({{"event", "motion"}, {"subtask", goal}, {"depth", 0}, {"result", ToJson(result)},
         {"summary", knowledge_.attempts.back().summary}});
  return result.success;
}

std::vector<std::string> ReplanLoop::MakePlan(const std::string& task, int depth) {
  std::vector<std::string> plan;
  for (int attempt = 0; attempt < std::max(1, settings_.plan_attempts); ++attempt) {
    plan = roles_.planner->Plan(task, knowledge_);
    Event({{"event", "plan"}, {"task", task}, {"depth", depth}, {"subtasks", plan}});
    if (plan.empty() || !Enabled(Role::kVerifier)) return plan;
    Verdict v = roles_.verifier->CheckPlan(task, plan, knowledge_);
    Event({{"event", "plan_verdict"}, {"task", task}, {"accept", v.accept}, {"reason", v.reason}});
    if (v.accept) return plan;
    knowledge_.notes.push_back(
        fmt::format("a plan for \"{}\" was rejected by the verifier: {}", task, v.reason));
  }
  return {};
}

bool ReplanLoop::Solve(const std::string& task, int depth) {
  std::vector<std::string> plan = MakePlan(task, depth);
  if (plan.empty()) {
    if (depth > 0 && AlreadyDone(task)) return true;
    Event({{"event", "no_plan"}, {"task", task}, {"depth", depth}});
    return false;
  }
  for (size_t i = 0; i < plan.size(); ++i) {
    const std::string& subtask = plan[i];
    const bool more = i + 1 < plan.size();
    if (Execute(subtask, depth)) {
      if (more && GoalReachedEarly(task, subtask)) return true;
      continue;
    }
    if (settings_.method == Method::kNoReplan) return false;
    bool solved = false;
    for (int stage = 1; stage <= settings_.max_replans && depth < settings_.max_depth; ++stage) {
      ++replans_;
      Event({{"event", "replan"}, {"subtask", subtask}, {"depth", depth}, {"stage", stage}});
      if (Enabled(Role::kPerceiver)) Diagnose(subtask, depth);
      if (Solve(subtask, depth + 1)) {
        solved = true;
        break;
      }
    }
    if (!solved) {
      Event({{"event", "subtask_failed"}, {"subtask", subtask}, {"depth", depth}});
      return false;
    }
    if (more && GoalReachedEarly(task, subtask)) return true;
  }
  return true;
}

void ReplanLoop::Diagnose(const std::string& subtask, int depth) {
  std::vector<std::string> questions = roles_.planner->WhyFailed(subtask, knowledge_);
  Event({{"event", "questions"}, {"subtask", subtask}, {"depth", depth}, {"questions", questions}});
  if (questions.empty()) return;
  // The moment the failed motion ended is worth showing only when the last thing done was that
  // motion (not a program that could not be written, not another subtask).
  const bool after_its_motion = !knowledge_.attempts.empty() &&
                                knowledge_.attempts.back().subtask == subtask &&
                                !knowledge_.attempts.back().program.empty();
  const Observation observation = Look("diagnose " + subtask, after_its_motion);
  if (roles_.perceiver->ListsAgainWhenDiagnosing()) {
    std::vector<std::string> seen = roles_.perceiver->ListObjects(observation);
    if (!seen.empty()) knowledge_.seen_objects = std::move(seen);
    Event({{"event", "objects_seen"}, {"objects", knowledge_.seen_objects},
           {"facts", knowledge_.scene_facts}, {"why", "diagnose " + subtask}});
  }
  Diagnosis diagnosis;
  diagnosis.subtask = subtask;
  diagnosis.motion_report = knowledge_.LastReport(subtask);
  diagnosis.after_attempts = static_cast<int>(knowledge_.attempts.size());
  for (const std::string& q : questions) {
    PerceiverAnswer a = roles_.perceiver->Answer(q, observation, knowledge_.objects);
    Event({{"event", "consensus"}, {"question", q}, {"answer", a.answer},
           {"agreeing_variants", a.agreeing_variants}, {"variants", a.variants},
           {"variant_answers", a.variant_answers}, {"objects", a.objects}, {"facts", a.facts}});
    diagnosis.answers.push_back(std::move(a));
  }
  if (Enabled(Role::kVerifier)) {
    Verdict v = roles_.verifier->CheckDiagnosis(diagnosis, knowledge_.objects);
    diagnosis.accepted = v.accept;
    diagnosis.inconclusive = v.accept && v.inconclusive;
    diagnosis.reason = v.reason;
    Event({{"event", "diagnosis_verdict"}, {"subtask", subtask}, {"accept", v.accept},
           {"inconclusive", diagnosis.inconclusive}, {"reason", v.reason}});
  }
  if (diagnosis.accepted) {
    knowledge_.diagnoses.push_back(std::move(diagnosis));
  } else {
    knowledge_.notes.push_back(fmt::format(
        "a diagnosis of why \"{}\" failed was rejected by the verifier: {}", subtask,
        diagnosis.reason));
  }
}

std::optional<RewardProgram> ReplanLoop::Translate(const std::string& subtask, int depth,
                                                   std::string* program_text) {
  TranslatorInput input{subtask,          knowledge_.goal, knowledge_.objects,
                        "",               "",              ValidNames(names_),
                        knowledge_.AttemptsAt(subtask), knowledge_.HistoryText()};
  for (int attempt = 0; attempt <= settings_.program_repairs; ++attempt) {
    std::string text = roles_.translator->Program(input);
    *program_text = text;
    if (text.empty()) {
      Event({{"event", "program"}, {"subtask", subtask}, {"depth", depth}, {"valid", false},
             {"errors", "the translator gave no program"}});
      return std::nullopt;
    }
    ParseResult parsed = ParseRewardProgram(text, names_);
    if (!parsed.ok()) {
      input.previous_program = text;
      input.previous_error = FormatProgramErrors(parsed.errors());
      Event({{"event", "program"}, {"subtask", subtask}, {"depth", depth}, {"valid", false},
             {"attempt", attempt}, {"errors", input.previous_error}});
      continue;
    }
    // A program that already failed for this subtask, run again: worth a mark in the trace.
    const bool repeats_failure =
        std::any_of(input.tried.begin(), input.tried.end(),
                    [&](const Attempt& a) { return !a.success && a.program == text; });
    Event({{"event", "program"}, {"subtask", subtask}, {"depth", depth}, {"valid", true},
           {"attempt", attempt}, {"program", text}, {"repeats_failed_program", repeats_failure}});
    if (!Enabled(Role::kVerifier)) return std::move(parsed).TakeProgram();
    Verdict v = roles_.verifier->CheckProgram(subtask, text, knowledge_);
    Event({{"event", "program_verdict"}, {"subtask", subtask}, {"accept", v.accept},
           {"reason", v.reason}});
    if (v.accept) return std::move(parsed).TakeProgram();
    input.previous_program = text;
    input.previous_error = "the verifier rejected the program: " + v.reason;
  }
  return std::nullopt;
}

bool ReplanLoop::Execute(const std::string& subtask, int depth) {
  ++subtasks_;
  Event({{"event", "subtask"}, {"subtask", subtask}, {"depth", depth}});
  std::string text;
  std::optional<RewardProgram> program = Translate(subtask, depth, &text);
  if (!program) {
    knowledge_.attempts.push_back(
        {subtask, depth, false, "no valid reward program could be written for it", ""});
    return false;
  }
  if (settings_.max_motion_calls > 0 && motion_calls_ >= settings_.max_motion_calls) {
    throw LoopStopped("motion call limit");
  }
  ++motion_calls_;
  MotionResult result = executor_.Execute(*program);
  motion_time_s_ += result.wall_time_s;
  knowledge_.attempts.push_back({subtask, depth, result.success, SummarizeMotion(result), text});
  Event({{"event", "motion"}, {"subtask", subtask}, {"depth", depth}, {"result", ToJson(result)},
         {"summary", knowledge_.attempts.back().summary}});
  return result.success;
}

}  // namespace replan
