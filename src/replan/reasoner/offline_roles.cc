#include "replan/reasoner/offline_roles.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>

#include "replan/common/error.h"

namespace replan::reasoner {

using nlohmann::json;

namespace {

// Runs one offline role call: reserves it in the budget, times it, counts it and writes a
// role_call event with its inputs and output (or the error it ended with).
template <typename Fn>
auto Record(RunContext& context, const std::string& role, const std::string& what, json inputs,
            Fn&& fn) {
  context.Reserve(1);
  const auto start = std::chrono::steady_clock::now();
  json output;
  std::string error;
  auto result = fn(output, error);
  RoleStats stats;
  stats.calls = 1;
  stats.failures = error.empty() ? 0 : 1;
  stats.latency_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  context.Add(role, stats);
  json event = {{"event", "role_call"}, {"role", role},        {"prompt", what},
                {"model", "offline"},   {"backend", "offline"}, {"attempt", 0},
                {"inputs", std::move(inputs)}, {"output", std::move(output)},
                {"latency_s", stats.latency_s}};
  if (!error.empty()) event["error"] = error;
  context.trace().Write(std::move(event));
  return result;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  size_t b = s.find_first_not_of(" \t\n");
  size_t e = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The line of a program that marks its primary term, without blanks; "" when none.
std::string PrimaryLine(const std::string& program) {
  size_t at = program.find("primary_reward=True");
  if (at == std::string::npos) return "";
  size_t b = program.rfind('\n', at);
  size_t e = program.find('\n', at);
  std::string line = program.substr(b == std::string::npos ? 0 : b + 1,
                                    e == std::string::npos ? std::string::npos : e - b - 1);
  line.erase(std::remove_if(line.begin(), line.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }),
             line.end());
  std::replace(line.begin(), line.end(), '\'', '"');
  return line;
}

// The views a question is answered in: the perturbed ones when there are any.
std::vector<const CameraView*> ConsensusViews(const Observation& observation) {
  std::vector<const CameraView*> out;
  for (size_t i = observation.views.size() > 1 ? 1 : 0; i < observation.views.size(); ++i) {
    if (observation.views[i].camera.name == observation.views[0].camera.name) {
      out.push_back(&observation.views[i]);
    }
  }
  return out;
}

}  // namespace

Reasoner::Reasoner(std::vector<ObjectEntry> objects, KnowledgeBase kb)
    : kb_(std::make_unique<KnowledgeBase>(std::move(kb))) {
  catalogue_ = std::make_unique<Catalogue>(std::move(objects), *kb_);
  parser_ = std::make_unique<GoalParser>(*catalogue_);
  planner_ = std::make_unique<SymbolicPlanner>(*catalogue_, *parser_);
  perception_ = std::make_unique<Perception>(*catalogue_);
}

std::string Reasoner::Program(const std::string& subtask, std::string* why) const {
  std::optional<Step> step = planner_->Read(subtask);
  if (!step) {
    try {
      Goal goal = planner_->GoalOf(subtask);
      if (goal.atoms.size() == 1) step = planner_->StepFor(goal.atoms.front());
      if (!step) {
        if (why) *why = fmt::format("no operator achieves {} in one step", goal.Text());
        return "";
      }
    } catch (const InputError& e) {
      if (why) *why = e.what();
      return "";
    }
  }
  const auto& b = step->binding;
  auto arg = [&](const std::string& var) {
    auto it = b.find(var);
    return it == b.end() ? std::string() : it->second;
  };
  // The name a step's other argument gives its grip ("the block's right end" for the right door).
  std::string near;
  for (const char* v : {"a", "c", "s", "y"}) {
    if (!arg(v).empty()) near = arg(v);
  }
  // Fills the template line by line; a line whose name slot has nothing to name (a support
  // without a top part) is left out, the other terms carry the step.
  std::string out = "reset_reward()\n";
  std::string unknown_fn;
  auto fill_line = [&](const std::string& line) -> std::optional<std::string> {
    std::string filled;
    for (size_t i = 0; i < line.size();) {
      if (line[i] != '{') {
        filled += line[i++];
        continue;
      }
      const size_t close = line.find('}', i);
      if (close == std::string::npos) {
        filled += line.substr(i);
        break;
      }
      const std::string slot = line.substr(i + 1, close - i - 1);
      i = close + 1;
      const size_t paren = slot.find('(');
      const std::string fn = paren == std::string::npos ? "" : slot.substr(0, paren);
      const std::string var =
          paren == std::string::npos ? slot : slot.substr(paren + 1, slot.size() - paren - 2);
      std::string value;
      if (fn.empty() && var == "holds") {
        for (const auto& h : step->holds) value += fmt::format("set_joint_fraction_reward(\"{}\", 1)\n", h);
        filled += value;
        continue;
      }
      if (fn.empty() && var == "distance_arg") {
        if (step->distance_m) filled += fmt::format(", distance={:.2f}", *step->distance_m);
        continue;
      }
      if (fn.empty()) {
        value = arg(var);
      } else if (fn == "handle") {
        value = catalogue_->HandleOf(arg(var));
      } else if (fn == "grip") {
        value = catalogue_->GripOf(arg(var), near);
      } else if (fn == "push_point") {
        value = step->distance_m ? catalogue_->GripOf(arg(var), near) : arg(var);
      } else if (fn == "place_in") {
        value = catalogue_->PlaceIn(arg(var));
      } else if (fn == "place_on") {
        value = catalogue_->PlaceOn(arg(var));
      } else {
        unknown_fn = fn;
        return std::nullopt;
      }
      if (value.empty()) return std::nullopt;
      filled += value;
    }
    return filled;
  };
  const std::string& text = step->op->program;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    auto filled = fill_line(text.substr(start, end - start));
    start = end + 1;
    if (!unknown_fn.empty()) {
      if (why) *why = fmt::format("operators.yaml: unknown template function '{}'", unknown_fn);
      return "";
    }
    if (!filled) continue;
    // A slot may have filled several lines ({holds}); keep the non-blank ones.
    for (size_t b = 0; b < filled->size();) {
      size_t e = filled->find('\n', b);
      if (e == std::string::npos) e = filled->size();
      const std::string line = filled->substr(b, e - b);
      const size_t first = line.find_first_not_of(" \t");
      if (first != std::string::npos) out += line.substr(first) + "\n";
      b = e + 1;
    }
  }
  return out + "execute_plan()\n";
}

PerceiverAnswer Reasoner::AnswerInView(const std::string& question, const ViewGeometry& g) {
  PerceiverAnswer a;
  a.question = question;
  const std::string q = Lower(question);
  std::string kind, name;
  for (const auto& [k, pattern] : kb_->questions) {
    const size_t slot = pattern.find("{0}");
    if (slot == std::string::npos) {
      if (q == Lower(pattern)) kind = k;
      continue;
    }
    std::string prefix = pattern.substr(0, slot), suffix = pattern.substr(slot + 3);
    for (std::string* s : {&prefix, &suffix}) {
      for (char& c : *s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (q.size() > prefix.size() + suffix.size() && q.rfind(prefix, 0) == 0 &&
        q.compare(q.size() - suffix.size(), suffix.size(), suffix) == 0) {
      kind = k;
      name = q.substr(prefix.size(), q.size() - prefix.size() - suffix.size());
    }
    if (!kind.empty()) break;
  }
  const Catalogue& cat = *catalogue_;
  if (kind.empty() || (!name.empty() && cat.ObjectOf(name).empty())) {
    a.answer = kind.empty() ? "I cannot answer that question"
                            : fmt::format("I do not know '{}'", name);
    return a;
  }
  std::vector<std::string> parts;
  auto articulations_of = [&](const std::string& n) {
    std::vector<const ArticulationInfo*> out;
    if (const ArticulationInfo* x = cat.FindArticulation(n); x && x->name == n) return std::vector{x};
    return cat.ArticulationsOf(n);
  };
  if (kind == "blocking") {
    for (const ArticulationInfo* art : articulations_of(name)) {
      auto blockers = perception_->Blockers(g, *art);
      if (blockers.empty()) {
        parts.push_back(fmt::format("nothing is in the way of {}", art->name));
        a.facts.push_back(Atom{"nothing_blocks", {art->name}}.Text());
        continue;
      }
      const std::string& x = blockers.front().object;
      parts.push_back(fmt::format("{} is in the way of {}", x, art->name));
      a.objects.push_back(x);
      a.facts.push_back(Atom{"blocks", {x, art->name}}.Text());
      a.facts.push_back(Atom{"extent", {x, fmt::format("{:.2f}", g.objects.at(x).extent_m)}}.Text());
    }
  } else if (kind == "state") {
    for (const ArticulationInfo* art : articulations_of(name)) {
      ArticulationState s = perception_->State(g, *art);
      if (s.state.empty()) {
        parts.push_back(fmt::format("{} cannot be seen", art->name));
        continue;
      }
      parts.push_back(fmt::format("{} is {}", art->name, s.state));
      a.facts.push_back(Atom{s.state, {art->name}}.Text());
    }
  } else if (kind == "unlockers") {
    for (const auto& o : cat.objects()) {
      if (!perception_->Visible(g, o.name)) continue;
      for (const char* affordance : {"actuator", "pressure_sensor"}) {
        if (!cat.Affords(o.name, affordance)) continue;
        parts.push_back(fmt::format("{} ({})", o.name, affordance));
        a.objects.push_back(o.name);
        a.facts.push_back(Atom{affordance, {o.name}}.Text());
      }
    }
    if (parts.empty()) parts.push_back("none");
  } else if (kind == "contents") {
    const std::string c = cat.ObjectOf(name);
    for (const auto& o : cat.objects()) {
      if (!o.movable || o.name == c || !perception_->Visible(g, o.name)) continue;
      if (perception_->Inside(g, o.name, c)) {
        parts.push_back(fmt::format("{} is in {}", o.name, c));
        a.facts.push_back(Atom{"inside", {o.name, c}}.Text());
      } else if (perception_->On(g, o.name, c)) {
        parts.push_back(fmt::format("{} is on {}", o.name, c));
        a.facts.push_back(Atom{"on", {o.name, c}}.Text());
      } else {
        continue;
      }
      a.objects.push_back(o.name);
    }
    if (parts.empty()) parts.push_back(fmt::format("nothing is in or on {}", c));
  } else if (kind == "where") {
    const std::string x = cat.ObjectOf(name);
    if (!perception_->Visible(g, x)) {
      parts.push_back(fmt::format("{} is not seen", x));
      a.facts.push_back(Atom{"hidden", {x}}.Text());
    } else {
      a.objects.push_back(x);
      a.facts.push_back(Atom{"visible", {x}}.Text());
      std::string where = fmt::format("{} is seen", x);
      for (const auto& c : cat.objects()) {
        if (c.name == x) continue;
        if (cat.Affords(c.name, "container") && perception_->Inside(g, x, c.name)) {
          where += ", in " + c.name;
          a.facts.push_back(Atom{"inside", {x, c.name}}.Text());
        } else if (perception_->On(g, x, c.name)) {
          where += ", on " + c.name;
          a.facts.push_back(Atom{"on", {x, c.name}}.Text());
        }
      }
      parts.push_back(where);
    }
  }
  a.answer = fmt::format("{}", fmt::join(parts, "; "));
  return a;
}

bool Reasoner::GoalHoldsInView(const std::string& goal_text, const ViewGeometry& g,
                               std::string* why, bool unjudged_holds) {
  Sizes sizes;
  for (const auto& [name, cloud] : g.objects) sizes[name] = cloud.extent_m;
  Goal goal = planner_->GoalOf(goal_text, &sizes);
  const Catalogue& cat = *catalogue_;
  for (const Atom& atom : goal.atoms) {
    const auto& x = atom.args;
    bool value = false;
    bool checked = true;
    if (atom.pred == "open" && x.size() == 1) {
      std::vector<const ArticulationInfo*> arts;
      if (const ArticulationInfo* a = cat.FindArticulation(x[0]); a && a->name == x[0]) {
        arts = {a};
      } else {
        arts = cat.ArticulationsOf(x[0]);
      }
      for (const ArticulationInfo* a : arts) value = value || perception_->State(g, *a).state == "open";
    } else if (atom.pred == "inside" && x.size() == 2) {
      value = perception_->Inside(g, x[0], x[1]);
    } else if (atom.pred == "on" && x.size() == 2) {
      value = perception_->On(g, x[0], x[1]) || perception_->Inside(g, x[0], x[1]);
    } else if (atom.pred == "visible" && x.size() == 1) {
      value = perception_->Visible(g, x[0]);
    } else if (atom.pred == "actuated" && x.size() == 1) {
      const ArticulationInfo* a = cat.FindArticulation(x[0]);
      value = a && perception_->State(g, *a).fraction >= 0.8;
    } else {
      checked = false;
    }
    if (!checked && !unjudged_holds) {
      if (why) *why = fmt::format("whether {} holds cannot be seen", atom.Text());
      return false;
    }
    if (!checked) continue;  // what the eyes cannot judge is taken as done
    if (value == atom.negated) {
      if (why) *why = fmt::format("{} does not hold in the view", atom.Text());
      return false;
    }
  }
  if (why) *why = fmt::format("{} holds in the view", goal.Text());
  return true;
}

// ---- planner ----

std::vector<std::string> OfflinePlanner::Plan(const std::string& task, const Knowledge& knowledge) {
  return Record(context_, "planner", "offline plan", {{"task", task}},
                [&](json& output, std::string& error) {
                  std::vector<std::string> plan;
                  try {
                    const SymbolicPlanner& p = r_.planner();
                    FactSet state = p.StateFrom(knowledge);
                    const Sizes sizes = SymbolicPlanner::SizesOf(state);
                    const Goal goal = p.GoalOf(task, &sizes);
                    output["goal"] = goal.Text();
                    output["state"] = Texts({state.all().begin(), state.all().end()});
                    for (const Step& step : p.Search(state, goal)) {
                      plan.push_back(p.Write(step, state));
                      state = p.Apply(step, state);
                    }
                    // Replanning a failed step into that same step again tries nothing new;
                    // once it failed twice with nothing learnt since, there is no plan.
                    if (plan.size() == 1 && plan.front() == task) {
                      size_t since = 0;
                      for (const auto& d : knowledge.diagnoses) {
                        since = std::max(since, static_cast<size_t>(d.after_attempts));
                      }
                      int failures = 0;
                      for (size_t i = since; i < knowledge.attempts.size(); ++i) {
                        failures += !knowledge.attempts[i].success && knowledge.attempts[i].subtask == task;
                      }
                      if (failures >= 2) {
                        plan.clear();
                        error = "it failed twice and nothing new is known since";
                        output["subtasks"] = plan;
                        return plan;
                      }
                    }
                    if (plan.empty()) {
                      error = p.Satisfied(goal, p.StateFrom(knowledge))
                                  ? "the goal already holds as far as is known"
                                  : "no sequence of operators reaches the goal from what is known";
                    }
                  } catch (const InputError& e) {
                    error = e.what();
                  }
                  output["subtasks"] = plan;
                  return plan;
                });
}

std::vector<std::string> OfflinePlanner::WhyFailed(const std::string& subtask,
                                                   const Knowledge& knowledge) {
  return Record(context_, "planner", "offline why_failed", {{"subtask", subtask}},
                [&](json& output, std::string& error) {
                  std::vector<std::string> questions;
                  const KnowledgeBase& kb = r_.kb();
                  if (auto step = r_.planner().Read(subtask)) {
                    auto it = kb.ask.find(step->op->name);
                    if (it != kb.ask.end()) {
                      for (const auto& [kind, var] : it->second) {
                        std::string q = kb.questions.at(kind);
                        const auto bound = step->binding.find(var);
                        if (const size_t at = q.find("{0}"); at != std::string::npos) {
                          if (bound == step->binding.end()) continue;
                          q.replace(at, 3, bound->second);
                        }
                        questions.push_back(q);
                      }
                    }
                  } else {
                    // Not in an operator's phrasing (the goal itself): ask where each object
                    // the goal names is.
                    std::vector<std::string> names;
                    try {
                      const Sizes sizes = SymbolicPlanner::SizesOf(r_.planner().StateFrom(knowledge));
                      for (const Atom& a : r_.planner().GoalOf(subtask, &sizes).atoms) {
                        for (const auto& arg : a.args) {
                          const std::string o = r_.catalogue().ObjectOf(arg);
                          if (!o.empty() && std::find(names.begin(), names.end(), o) == names.end()) {
                            names.push_back(o);
                          }
                        }
                      }
                    } catch (const InputError&) {
                      for (const auto& o : r_.catalogue().objects()) {
                        if (subtask.find(o.name) != std::string::npos) names.push_back(o.name);
                      }
                    }
                    for (const auto& name : names) {
                      std::string q = kb.questions.at("where");
                      q.replace(q.find("{0}"), 3, name);
                      questions.push_back(q);
                    }
                  }
                  if (questions.empty()) error = "no question fits the failed subtask";
                  output["questions"] = questions;
                  return questions;
                });
}

// ---- perceiver ----

std::vector<std::string> OfflinePerceiver::ListObjects(const Observation& observation) {
  return Record(context_, "perceiver", "offline objects", json::object(),
                [&](json& output, std::string& error) {
                  std::vector<std::string> seen;
                  if (observation.empty()) {
                    error = "no view to look at";
                    return seen;
                  }
                  const ViewGeometry g = Measure(observation.views.front());
                  for (const auto& o : r_.catalogue().objects()) {
                    if (r_.perception().Visible(g, o.name)) seen.push_back(o.name);
                  }
                  output["objects"] = seen;
                  return seen;
                });
}

std::vector<std::string> OfflinePerceiver::Facts(const Observation& observation) {
  return Record(context_, "perceiver", "offline facts", json::object(),
                [&](json& output, std::string& error) {
                  std::vector<std::string> facts;
                  if (observation.empty()) {
                    error = "no view to look at";
                  } else {
                    facts = Texts(r_.perception().Facts(Measure(observation.views.front())));
                  }
                  output["facts"] = facts;
                  return facts;
                });
}

PerceiverAnswer OfflinePerceiver::Answer(const std::string& question,
                                         const Observation& observation,
                                         const std::vector<ObjectEntry>&) {
  return Record(context_, "perceiver", "offline question", {{"question", question}},
                [&](json& output, std::string& error) {
                  PerceiverAnswer consensus;
                  consensus.question = question;
                  std::vector<PerceiverAnswer> answers;
                  for (const CameraView* view : ConsensusViews(observation)) {
                    answers.push_back(r_.AnswerInView(question, Measure(*view)));
                  }
                  if (answers.empty()) {
                    error = "no view to look at";
                    return consensus;
                  }
                  std::map<std::string, int> votes;
                  for (const auto& a : answers) votes[a.answer]++;
                  // The most common answer; ties go to the earliest view's.
                  const PerceiverAnswer* best = &answers.front();
                  for (const auto& a : answers) {
                    if (votes[a.answer] > votes[best->answer]) best = &a;
                  }
                  consensus = *best;
                  consensus.question = question;
                  consensus.agreeing_variants = votes[best->answer];
                  consensus.variants = static_cast<int>(answers.size());
                  for (const auto& a : answers) consensus.variant_answers.push_back(a.answer);
                  output = {{"answer", consensus.answer},
                            {"agreeing", consensus.agreeing_variants},
                            {"variants", consensus.variants},
                            {"facts", consensus.facts}};
                  return consensus;
                });
}

// ---- translator ----

std::string OfflineTranslator::Program(const TranslatorInput& input) {
  return Record(context_, "translator", "offline program", {{"subtask", input.subtask}},
                [&](json& output, std::string& error) {
                  std::string why;
                  std::string program = r_.Program(input.subtask, &why);
                  if (program.empty()) error = why;
                  output["program"] = program;
                  return program;
                });
}

// ---- verifier ----

Verdict OfflineVerifier::CheckPlan(const std::string& task, const std::vector<std::string>& subtasks,
                                   const Knowledge& knowledge) {
  return Record(context_, "verifier", "offline plan check", {{"task", task}, {"subtasks", subtasks}},
                [&](json& output, std::string&) {
                  Verdict v;
                  const SymbolicPlanner& p = r_.planner();
                  try {
                    FactSet state = p.StateFrom(knowledge);
                    const Sizes sizes = SymbolicPlanner::SizesOf(state);
                    const Goal goal = p.GoalOf(task, &sizes);
                    for (size_t i = 0; i < subtasks.size() && v.accept; ++i) {
                      auto step = p.Read(subtasks[i]);
                      if (!step) {
                        v = {false, fmt::format("step {} \"{}\" is no operator this robot knows", i + 1,
                                                subtasks[i])};
                      } else if (!p.Applicable(*step, state)) {
                        std::string unmet;
                        for (const Atom& a : step->op->pre) {
                          if (!p.Holds(Bind(a, step->binding), state)) unmet = Bind(a, step->binding).Text();
                        }
                        v = {false, fmt::format("step {} \"{}\" needs {} first", i + 1, subtasks[i], unmet)};
                      } else {
                        state = p.Apply(*step, state);
                      }
                    }
                    if (v.accept && !p.Satisfied(goal, state)) {
                      v = {false, fmt::format("after the plan, {} would still not hold", goal.Text())};
                    }
                    if (v.accept) v.reason = fmt::format("every step is possible in turn and reaches {}", goal.Text());
                  } catch (const InputError& e) {
                    v = {false, std::string("cannot read the task: ") + e.what()};
                  }
                  output = {{"accept", v.accept}, {"reason", v.reason}};
                  return v;
                });
}

Verdict OfflineVerifier::CheckProgram(const std::string& subtask, const std::string& program,
                                      const Knowledge&) {
  return Record(context_, "verifier", "offline program check", {{"subtask", subtask}},
                [&](json& output, std::string&) {
                  Verdict v;
                  std::string why;
                  const std::string expected = r_.Program(subtask, &why);
                  if (expected.empty()) {
                    v = {true, "the subtask is no operator of the rules, so its program is not checked: " + why};
                  } else if (PrimaryLine(program) != PrimaryLine(expected)) {
                    v = {false, fmt::format("for \"{}\" the primary term should be {}", subtask,
                                            PrimaryLine(expected))};
                  } else {
                    v = {true, "the primary term matches the subtask's operator and objects"};
                  }
                  output = {{"accept", v.accept}, {"reason", v.reason}};
                  return v;
                });
}

Verdict OfflineVerifier::CheckDiagnosis(const Diagnosis& diagnosis,
                                        const std::vector<ObjectEntry>& objects) {
  return Record(context_, "verifier", "offline diagnosis check", {{"subtask", diagnosis.subtask}},
                [&](json& output, std::string&) {
                  Verdict v{true, "every answer names scene objects and most views agree"};
                  for (const auto& a : diagnosis.answers) {
                    auto unknown = UnknownObjects(a.objects, objects);
                    if (!unknown.empty()) {
                      v = {false, fmt::format("the answer to \"{}\" names {}, which the scene does not have",
                                              a.question, fmt::join(unknown, ", "))};
                      break;
                    }
                    // A cause in the way must be a thing the arm can move, seen in the answer.
                    bool cause_ok = true;
                    for (const auto& text : a.facts) {
                      auto fact = ParseAtom(text);
                      if (!fact || fact->pred != "blocks" || fact->args.size() != 2) continue;
                      const bool named = std::find(a.objects.begin(), a.objects.end(), fact->args[0]) != a.objects.end();
                      if (!named || !r_.catalogue().Is(fact->args[0], "movable")) {
                        v = {false, fmt::format("the answer to \"{}\" blames {}, which it does not show as a "
                                                "movable object in the way", a.question, fact->args[0])};
                        cause_ok = false;
                      }
                    }
                    if (!cause_ok) break;
                    if (a.variants > 0 && 2 * a.agreeing_variants <= a.variants) {
                      v = {false, fmt::format("only {} of {} views agree on \"{}\"", a.agreeing_variants,
                                              a.variants, a.question)};
                      break;
                    }
                  }
                  output = {{"accept", v.accept}, {"reason", v.reason}};
                  return v;
                });
}

Verdict OfflineVerifier::ConfirmGoal(const std::string& goal, const Observation& observation) {
  return CheckGoal(goal, observation, false);
}

Verdict OfflineVerifier::ConfirmGoalEarly(const std::string& goal, const Observation& observation) {
  return CheckGoal(goal, observation, true);
}

Verdict OfflineVerifier::CheckGoal(const std::string& goal, const Observation& observation,
                                   bool early) {
  return Record(context_, "verifier", early ? "offline early goal check" : "offline goal check",
                {{"goal", goal}},
                [&](json& output, std::string& error) {
                  Verdict v{false, "no view to look at"};
                  std::vector<const CameraView*> views;
                  for (const auto& view : observation.views) {
                    if (view.camera.name == observation.views.front().camera.name) views.push_back(&view);
                  }
                  int yes = 0;
                  std::string why;
                  try {
                    for (const CameraView* view : views) {
                      if (r_.GoalHoldsInView(goal, Measure(*view), &why, !early)) ++yes;
                    }
                    if (!views.empty()) {
                      v.accept = 2 * yes > static_cast<int>(views.size());
                      v.reason = fmt::format("{} ({} of {} views)", why, yes, views.size());
                    }
                  } catch (const InputError& e) {
                    error = e.what();
                    v = {false, std::string("cannot read the goal: ") + e.what()};
                  }
                  output = {{"accept", v.accept}, {"reason", v.reason}};
                  return v;
                });
}

}  // namespace replan::reasoner
