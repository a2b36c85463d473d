#include "replan/agent/llm_roles.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "replan/agent/grounding.h"
#include "replan/common/error.h"

namespace replan {

using nlohmann::json;

namespace {

// {"type":"object", properties, every one required, no extras} (OpenAI strict mode).
json ObjectSchema(json properties) {
  json required = json::array();
  for (const auto& [name, value] : properties.items()) required.push_back(name);
  return {{"type", "object"},
          {"properties", std::move(properties)},
          {"required", required},
          {"additionalProperties", false}};
}

json StringList(int min_items, int max_items) {
  return {{"type", "array"},
          {"items", {{"type", "string"}}},
          {"minItems", min_items},
          {"maxItems", max_items}};
}

// Rejects lists with an empty or blank string.
std::string NoBlankItems(const json& list, const std::string& what) {
  for (const auto& item : list) {
    if (item.get<std::string>().find_first_not_of(" \t\n") == std::string::npos) {
      return what + " must not contain empty strings";
    }
  }
  return "";
}

std::string Numbered(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += fmt::format("{}. {}\n", i + 1, items[i]);
  return out.empty() ? "(none)\n" : out;
}

std::vector<std::string> Strings(const json& list) {
  std::vector<std::string> out;
  for (const auto& item : list) out.push_back(item.get<std::string>());
  return out;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  size_t b = s.find_first_not_of(" \t\n.");
  size_t e = s.find_last_not_of(" \t\n.");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The perceiver question's `pictures`: what each image shows.
constexpr const char* kOnePicture = "The picture shows the scene now.";
constexpr const char* kTwoPictures =
    "The first picture shows the scene now, after the arm drew back from where it worked (it "
    "may still be in view, but it no longer touches anything); the second shows the moment the "
    "failed motion ended, with the hand where it stopped.";

// The goal check's `stage`: at the end of the plan, or before it (an acceptance skips the rest).
constexpr const char* kPlanEnded = "The robot has carried out its whole plan.";
constexpr const char* kPlanGoingOn =
    "The robot is partway through its plan. If you accept, the rest of the plan is skipped, so "
    "accept only when the picture shows the goal fully achieved already.";

}  // namespace

std::string ReadRewardApiDoc() {
  std::string path = std::string(REPLAN_SOURCE_DIR) + "/docs/reward-api.md";
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the reward API description '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // The part after the rule is for people maintaining the parser, not for the model.
  size_t human = text.find("\n---\n");
  return human == std::string::npos ? text : text.substr(0, human);
}

// ---- planner ----

LlmPlanner::LlmPlanner(RoleContext& context)
    : context_(context), plan_(LoadPrompt("planner")),
      why_failed_(LoadPrompt("planner_why_failed")) {}

std::vector<std::string> LlmPlanner::Plan(const std::string& task, const Knowledge& knowledge) {
  RoleCall call;
  call.role = "planner";
  call.prompt = &plan_;
  call.values = {{"goal", knowledge.goal},
                 {"task", task},
                 {"objects", FormatObjectList(knowledge.objects)},
                 {"seen_objects", knowledge.SeenText()},
                 {"history", knowledge.HistoryText()}};
  call.schema_name = "plan";
  call.schema = ObjectSchema({{"reasoning", {{"type", "string"}}}, {"subtasks", StringList(1, 12)}});
  call.check = [](const json& j) { return NoBlankItems(j["subtasks"], "subtasks"); };
  auto answer = context_.Ask(call);
  return answer ? Strings((*answer)["subtasks"]) : std::vector<std::string>{};
}

std::vector<std::string> LlmPlanner::WhyFailed(const std::string& subtask,
                                               const Knowledge& knowledge) {
  RoleCall call;
  call.role = "planner";
  call.prompt = &why_failed_;
  call.values = {{"goal", knowledge.goal},
                 {"subtask", subtask},
                 {"result", knowledge.LastReport(subtask)},
                 {"objects", FormatObjectList(knowledge.objects)},
                 {"history", knowledge.HistoryText()}};
  call.schema_name = "questions";
  call.schema = ObjectSchema({{"questions", StringList(1, 3)}});
  call.check = [](const json& j) { return NoBlankItems(j["questions"], "questions"); };
  auto answer = context_.Ask(call);
  return answer ? Strings((*answer)["questions"]) : std::vector<std::string>{};
}

// ---- perceiver ----

LlmPerceiver::LlmPerceiver(RoleContext& context, int variants)
    : context_(context), variants_(variants), objects_(LoadPrompt("perceiver_objects")),
      question_(LoadPrompt("perceiver_question")), consensus_(LoadPrompt("perceiver_consensus")) {
  PromptTemplate wordings = LoadPrompt("perceiver_variants");
  std::istringstream lines(wordings.user);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("- ", 0) == 0) wordings_.push_back(line.substr(2));
  }
  if (variants_ < 1 || variants_ > static_cast<int>(wordings_.size())) {
    throw InputError(fmt::format("{}: {} variants asked but the file has {} lines '- ...'",
                                 wordings.file, variants_, wordings_.size()));
  }
}

std::vector<std::string> LlmPerceiver::Variants(const std::string& question) const {
  std::vector<std::string> out;
  for (int i = 0; i < variants_; ++i) {
    out.push_back(FillPrompt(wordings_[i], {{"question", question}}, "prompts/perceiver_variants.md"));
  }
  return out;
}

std::vector<std::string> LlmPerceiver::ListObjects(const Observation& observation) {
  const std::string png = observation.Png();
  RoleCall call;
  call.role = "perceiver";
  call.prompt = &objects_;
  call.png = png;
  call.inputs = {{"image", context_.trace().WriteImage(png, "scene")}};
  call.schema_name = "objects";
  call.schema = ObjectSchema({{"objects", StringList(0, 40)}});
  auto answer = context_.Ask(call);
  return answer ? Strings((*answer)["objects"]) : std::vector<std::string>{};
}

PerceiverAnswer LlmPerceiver::Answer(const std::string& question, const Observation& observation,
                                     const std::vector<ObjectEntry>& objects) {
  const std::string png = observation.Png();
  const std::string end_png = observation.MotionEndPng();
  PerceiverAnswer result;
  result.question = question;
  const std::string image = context_.trace().WriteImage(png, "scene");
  const std::string end_image =
      end_png.empty() ? "" : context_.trace().WriteImage(end_png, "motion_end");
  const std::string object_list = FormatObjectList(objects);
  std::vector<RoleCall> calls;
  for (const std::string& wording : Variants(question)) {
    RoleCall call;
    call.role = "perceiver";
    call.prompt = &question_;
    call.values = {{"question", wording},
                   {"objects", object_list},
                   {"pictures", end_png.empty() ? kOnePicture : kTwoPictures}};
    call.inputs = {{"question", wording}, {"image", image}};
    call.png = png;
    if (!end_png.empty()) {
      call.more_pngs = {end_png};
      call.inputs["motion_end_image"] = end_image;
    }
    call.schema_name = "perceiver_answer";
    call.schema = ObjectSchema({{"answer", {{"type", "string"}}}});
    calls.push_back(std::move(call));
  }
  auto answers = context_.AskAll(calls);
  result.variants = static_cast<int>(answers.size());
  // Plurality of the normalised answers: the fallback when the consensus call fails.
  std::map<std::string, int> tally;
  std::string plurality;
  for (const auto& a : answers) {
    std::string text = a ? (*a)["answer"].get<std::string>() : "";
    result.variant_answers.push_back(text);
    if (text.empty()) continue;
    int n = ++tally[Lower(text)];
    if (n > tally[Lower(plurality)] || plurality.empty()) plurality = text;
  }
  std::string listed;
  for (size_t i = 0; i < result.variant_answers.size(); ++i) {
    listed += fmt::format("{}. Q: {}\n   A: {}\n", i + 1, calls[i].values["question"],
                          result.variant_answers[i].empty() ? "(no answer)"
                                                            : result.variant_answers[i]);
  }
  RoleCall call;
  call.role = "consensus";
  call.prompt = &consensus_;
  call.values = {{"question", question},
                 {"answers", listed},
                 {"variants", std::to_string(result.variants)},
                 {"objects", object_list}};
  call.schema_name = "consensus";
  call.schema = ObjectSchema({{"answer", {{"type", "string"}}},
                               {"agreeing_variants",
                                {{"type", "integer"}, {"minimum", 0}, {"maximum", result.variants}}},
                               {"objects", StringList(0, 10)}});
  if (auto c = context_.Ask(call)) {
    result.answer = (*c)["answer"].get<std::string>();
    result.agreeing_variants = (*c)["agreeing_variants"].get<int>();
    result.objects = Strings((*c)["objects"]);
  } else {
    result.answer = plurality;
    result.agreeing_variants = plurality.empty() ? 0 : tally[Lower(plurality)];
  }
  return result;
}

// ---- translator ----

LlmTranslator::LlmTranslator(RoleContext& context, std::string api_doc)
    : context_(context), api_doc_(api_doc.empty() ? ReadRewardApiDoc() : std::move(api_doc)),
      prompt_(LoadPrompt("translator")) {}

std::string LlmTranslator::Program(const TranslatorInput& input) {
  RoleCall call;
  call.role = "translator";
  call.prompt = &prompt_;
  std::string repair = "";
  if (!input.previous_error.empty()) {
    repair = fmt::format(
        "\nYour previous program for this subtask was rejected.\n\nPrevious program:\n```python\n{}\n"
        "```\n\nErrors:\n{}\n\nWrite a corrected program.",
        input.previous_program, input.previous_error);
  }
  call.values = {{"api", api_doc_},
                 {"goal", input.goal},
                 {"subtask", input.subtask},
                 {"objects", FormatObjectList(input.objects)},
                 {"tried", FormatTried(input.tried)},
                 {"history", input.history.empty() ? "none yet\n" : input.history},
                 {"repair", repair}};
  call.inputs = {{"api", "docs/reward-api.md"},
                 {"goal", input.goal},
                 {"subtask", input.subtask},
                 {"objects", call.values["objects"]},
                 {"tried", call.values["tried"]},
                 {"history", call.values["history"]},
                 {"previous_program", input.previous_program},
                 {"previous_error", input.previous_error}};
  call.schema_name = "reward_program";
  call.schema = ObjectSchema({{"reasoning", {{"type", "string"}}}, {"program", {{"type", "string"}}}});
  call.check = [](const json& j) {
    return j["program"].get<std::string>().empty() ? std::string("program must not be empty") : "";
  };
  call.max_tokens = 1500;
  auto answer = context_.Ask(call);
  if (!answer) return "";
  // Names the model wrote in its own words ("red bar") become catalogue names.
  GroundedProgram grounded =
      GroundProgramNames((*answer)["program"].get<std::string>(), input.objects, input.valid_names);
  if (!grounded.names.empty()) {
    context_.trace().Write({{"event", "grounding"}, {"subtask", input.subtask},
                            {"names", grounded.names}});
  }
  return std::move(grounded.text);
}

// ---- verifier ----

LlmVerifier::LlmVerifier(RoleContext& context)
    : context_(context), plan_(LoadPrompt("verifier_plan")),
      program_(LoadPrompt("verifier_program")), diagnosis_(LoadPrompt("verifier_diagnosis")),
      goal_(LoadPrompt("verifier_goal")) {}

Verdict LlmVerifier::Ask(const PromptTemplate& prompt, std::map<std::string, std::string> values,
                         const std::string& png, bool accept_unanswered) {
  RoleCall call;
  call.role = "verifier";
  call.prompt = &prompt;
  call.values = std::move(values);
  if (!png.empty()) {
    call.png = png;
    call.inputs = call.values;
    call.inputs["image"] = context_.trace().WriteImage(png, "scene");
  }
  call.schema_name = "verdict";
  call.schema = ObjectSchema({{"accept", {{"type", "boolean"}}}, {"reason", {{"type", "string"}}}});
  auto answer = context_.Ask(call);
  if (!answer) {
    return accept_unanswered
               ? Verdict{true, "the verifier gave no usable answer; accepted unchecked"}
               : Verdict{false, "the verifier gave no usable answer; not accepted"};
  }
  return {(*answer)["accept"].get<bool>(), (*answer)["reason"].get<std::string>()};
}

Verdict LlmVerifier::CheckPlan(const std::string& task, const std::vector<std::string>& subtasks,
                               const Knowledge& knowledge) {
  return Ask(plan_, {{"goal", knowledge.goal},
                     {"task", task},
                     {"plan", Numbered(subtasks)},
                     {"objects", FormatObjectList(knowledge.objects)},
                     {"seen_objects", knowledge.SeenText()},
                     {"history", knowledge.HistoryText()}});
}

Verdict LlmVerifier::CheckProgram(const std::string& subtask, const std::string& program,
                                  const Knowledge& knowledge) {
  return Ask(program_, {{"subtask", subtask},
                        {"program", program},
                        {"objects", FormatObjectList(knowledge.objects)},
                        {"tried", FormatTried(knowledge.AttemptsAt(subtask))},
                        {"history", knowledge.HistoryText()}});
}

Verdict LlmVerifier::CheckDiagnosis(const Diagnosis& diagnosis,
                                    const std::vector<ObjectEntry>& objects) {
  std::vector<std::string> mentioned;
  std::string answers;
  for (const auto& a : diagnosis.answers) {
    mentioned.insert(mentioned.end(), a.objects.begin(), a.objects.end());
    answers += fmt::format("Q: {}\nA: {} ({} of {} views agree)\n", a.question, a.answer,
                           a.agreeing_variants, a.variants);
  }
  std::vector<std::string> unknown = UnknownObjects(mentioned, objects);
  if (!unknown.empty()) {
    std::vector<std::string> names;
    for (const auto& o : objects) names.push_back(o.name);
    Verdict verdict{false, fmt::format("the diagnosis names objects the scene does not have: {}; "
                                       "the scene's objects are: {}",
                                       fmt::join(unknown, ", "), fmt::join(names, ", "))};
    context_.trace().Write({{"event", "verifier_check"},
                            {"check", "diagnosis_objects"},
                            {"subtask", diagnosis.subtask},
                            {"mentioned", mentioned},
                            {"unknown", unknown},
                            {"verdict", false},
                            {"reason", verdict.reason}});
    return verdict;
  }
  RoleCall call;
  call.role = "verifier";
  call.prompt = &diagnosis_;
  call.values = {{"subtask", diagnosis.subtask},
                 {"result", diagnosis.motion_report.empty() ? "(not given)"
                                                            : diagnosis.motion_report},
                 {"answers", answers},
                 {"objects", FormatObjectList(objects)}};
  call.schema_name = "diagnosis_verdict";
  call.schema = ObjectSchema(
      {{"verdict", {{"type", "string"}, {"enum", {"consistent", "inconclusive", "rejected"}}}},
       {"reason", {{"type", "string"}}}});
  auto answer = context_.Ask(call);
  if (!answer) return {true, "the verifier gave no usable answer; accepted unchecked"};
  const std::string verdict = (*answer)["verdict"].get<std::string>();
  return {verdict != "rejected", (*answer)["reason"].get<std::string>(), verdict == "inconclusive"};
}

Verdict LlmVerifier::ConfirmGoal(const std::string& goal, const Observation& observation) {
  return Ask(goal_, {{"goal", goal}, {"stage", kPlanEnded}}, observation.Png());
}

Verdict LlmVerifier::ConfirmGoalEarly(const std::string& goal, const Observation& observation) {
  // Without a usable answer the plan goes on: skipping its rest unchecked could end a run early.
  return Ask(goal_, {{"goal", goal}, {"stage", kPlanGoingOn}}, observation.Png(), false);
}

}  // namespace replan
