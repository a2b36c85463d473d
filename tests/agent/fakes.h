// Test doubles for the agent: a scripted ChatModel and an Executor without physics that plays a
// T3-like cabinet (a red block through the handles keeps the door shut until it is pushed away).
#pragma once

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "replan/agent/replan_loop.h"
#include "replan/llm/chat_model.h"
#include "replan/llm/structured.h"

namespace replan::testing {

// The whole text of a request's first user message.
inline std::string UserText(const ChatRequest& r) {
  std::string out;
  for (const auto& p : r.messages.front().parts) {
    if (p.kind == ContentPart::Kind::kText) out += p.text;
  }
  return out;
}

// The value after "<label>: " on its line in `text`, or "".
inline std::string LineAfter(const std::string& text, const std::string& label) {
  size_t at = text.find(label + ": ");
  if (at == std::string::npos) return "";
  at += label.size() + 2;
  return text.substr(at, text.find('\n', at) - at);
}

// Answers by "<tag>/<schema name>" ("planner/plan", "planner/questions", "perceiver/objects",
// "perceiver/perceiver_answer", "consensus/consensus", "translator/reward_program",
// "verifier/verdict") with a handler; records every request.
class ScriptedModel : public ChatModel {
 public:
  using Handler = std::function<std::string(const ChatRequest&)>;

  void On(const std::string& key, Handler handler) { handlers_[key] = std::move(handler); }
  // Answers in order; the last one repeats.
  void Queue(const std::string& key, std::vector<std::string> answers) {
    auto queue = std::make_shared<std::vector<std::string>>(std::move(answers));
    auto next = std::make_shared<size_t>(0);
    On(key, [queue, next](const ChatRequest&) {
      size_t i = std::min(*next, queue->size() - 1);
      ++*next;
      return (*queue)[i];
    });
  }

  ChatResponse Complete(const ChatRequest& request) override {
    const std::string key =
        request.tag + "/" + (request.json_schema ? request.json_schema->name : "");
    Handler handler;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      requests_.push_back(request);
      auto it = handlers_.find(key);
      if (it == handlers_.end()) throw ChatError(ChatErrorKind::kBadRequest, "no script for " + key);
      handler = it->second;
    }
    ChatResponse response;
    response.text = handler(request);
    response.model = "scripted";
    response.json = ExtractJson(response.text);
    if (!response.json) response.json_error = "the answer is not JSON";
    response.usage.input_tokens = 100;
    response.usage.output_tokens = 10;
    return response;
  }
  std::string Name() const override { return "scripted:test"; }

  // Requests whose key is `key` (or whose tag is `key` when it has no '/').
  std::vector<ChatRequest> Requests(const std::string& key) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<ChatRequest> out;
    for (const auto& r : requests_) {
      std::string k = r.tag + "/" + (r.json_schema ? r.json_schema->name : "");
      if (k == key || r.tag == key) out.push_back(r);
    }
    return out;
  }
  int Calls(const std::string& key) const { return static_cast<int>(Requests(key).size()); }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Handler> handlers_;
  std::vector<ChatRequest> requests_;
};

inline std::string Program(const std::string& text) {
  nlohmann::json j = {{"reasoning", "r"}, {"program", text}};
  return j.dump();
}

constexpr const char* kOpenProgram =
    "reset_reward()\n"
    "minimize_l2_distance_reward(\"palm\", \"wooden_cabinet_right_handle\")\n"
    "set_joint_fraction_reward(\"wooden_cabinet_right_door\", 1, primary_reward=True)\n"
    "execute_plan()";
constexpr const char* kRemoveBlockProgram =
    "minimize_l2_distance_reward(\"palm\", \"red_block_right_side\")\n"
    "maximize_l2_distance_reward(\"red_block\", \"wooden_cabinet_right_handle\", "
    "primary_reward=True)";
constexpr const char* kPlaceProgram =
    "minimize_l2_distance_reward(\"palm\", \"yellow_cube\")\n"
    "minimize_l2_distance_reward(\"yellow_cube\", \"wooden_cabinet_inside\", primary_reward=True)";

// A cabinet whose door opens only once the red block was pushed away; the cube goes in only
// through an open door. Task success (judged by the test, as a harness would): `cube_inside`.
class FakeExecutor : public Executor {
 public:
  std::vector<ObjectEntry> Objects() const override {
    return {{"wooden_cabinet", "cabinet", "brown", "",
             {"wooden_cabinet_right_handle", "wooden_cabinet_inside"},
             {"wooden_cabinet_right_door"}, {"hinge"}, {0.0}, {1.5}, false},
            {"red_block", "block", "red", "", {"red_block_right_side"}, {}, {}, {}, {}, true},
            {"yellow_cube", "cube", "yellow", "", {}, {}, {}, {}, {}, true}};
  }
  ProgramNames Names() const override {
    ProgramNames n;
    n.points = {"palm", "wooden_cabinet", "wooden_cabinet_right_handle", "wooden_cabinet_inside",
                "red_block", "red_block_right_side", "yellow_cube"};
    n.articulations = {"wooden_cabinet", "wooden_cabinet_right_door"};
    n.objects = {"wooden_cabinet", "red_block", "yellow_cube"};
    return n;
  }
  MotionResult Execute(const RewardProgram& program) override {
    ++executed;
    if (on_execute) on_execute();
    const RewardTerm& primary = program.terms[program.primary_index];
    bool ok = false;
    if (primary.kind == TermKind::kMaximizeDistance && primary.a == "red_block") {
      blocked = false;
      ok = true;
    } else if (primary.kind == TermKind::kJointFraction) {
      door_open = !blocked;
      ok = door_open;
    } else if (primary.kind == TermKind::kMinimizeDistance && primary.a == "yellow_cube") {
      cube_inside = door_open;
      ok = cube_inside && !place_stops_short;
    }
    MotionResult r;
    r.success = ok;
    r.reason = ok ? MotionReason::kConverged : MotionReason::kTimeout;
    r.attempts = ok ? 1 : 2;
    r.control_steps = ok ? 300 : 1000;
    r.terms = {{"primary", true, 1.0, ok ? 0.01 : 0.9}};
    if (!ok && blocked) r.touched = {"red_block"};
    return r;
  }
  // A 2 x 2 colour image whose pixels encode how many looks came before, so successive images
  // differ (the trace keeps one file per distinct image).
  Observation Observe(const ObservationRequest& request) override {
    last_request = request;
    const int n = renders++;
    CameraView view;
    view.camera.name = "scene";
    view.camera.width = 2;
    view.camera.height = 2;
    view.rgb.width = 2;
    view.rgb.height = 2;
    view.rgb.rgb.assign(12, static_cast<uint8_t>(n & 0xff));
    view.rgb.rgb[0] = static_cast<uint8_t>((n >> 8) & 0xff);
    Observation observation;
    observation.views.push_back(view);
    if (request.motion_end && executed > 0) {
      view.variant = kMotionEndVariant;
      view.rgb.rgb.assign(12, 200);  // the hand where the motion stopped
      observation.views.push_back(std::move(view));
    }
    return observation;
  }

  bool blocked = true;
  bool door_open = false;
  bool cube_inside = false;
  // The place motion puts the cube inside but reports a timeout, as a motion stopping just short
  // of its threshold does.
  bool place_stops_short = false;
  int executed = 0;
  int renders = 0;
  ObservationRequest last_request;
  std::function<void()> on_execute;
};

}  // namespace replan::testing
