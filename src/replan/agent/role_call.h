// What every LLM role shares: one structured model call with bounded retries on bad output, the
// run's model-call budget, the stop flag, per-role counters and a trace event per attempt.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "replan/agent/prompt.h"
#include "replan/agent/trace.h"
#include "replan/llm/chat_model.h"

namespace replan {

// Thrown when a run limit is reached or a stop was asked; the loop ends at the next event
// boundary with this reason ("interrupted", "model call limit", "motion call limit").
class LoopStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One structured call of a role.
struct RoleCall {
  std::string role;                              // "planner", "perceiver", ... (the request tag)
  const PromptTemplate* prompt = nullptr;        // the template to fill
  std::map<std::string, std::string> values;     // placeholder values
  nlohmann::json inputs;                         // what the trace records as inputs
  std::string schema_name;                       // JsonSchema name
  nlohmann::json schema;                         // the answer's JSON schema
  std::string png;                               // optional image sent after the text
  int retries = 2;                               // extra attempts after bad output
  int max_tokens = 1024;                         // answer length limit
  double temperature = 0.0;                      // sampling temperature
  // Extra checks on a schema-valid answer: "" when fine, else what to tell the model.
  std::function<std::string(const nlohmann::json&)> check;
};

// Counters of one role.
struct RoleStats {
  int64_t calls = 0;          // requests sent (each retry counts)
  int64_t failures = 0;       // role calls that gave no usable answer after all retries
  int64_t input_tokens = 0;
  int64_t output_tokens = 0;
  double cost_usd = 0;
  double latency_s = 0;
};

class RoleContext {
 public:
  // `max_model_calls` <= 0: unlimited. `stop` may be null.
  RoleContext(ChatModel& model, Trace& trace, int max_model_calls = 0,
              const std::atomic<bool>* stop = nullptr);

  // Sends `call`, validates the answer against its schema and `check`, and on bad output asks
  // again (with the error) up to `call.retries` times. Returns the answer, or nullopt after a
  // clear failure event in the trace. Throws LoopStopped at the budget or a stop.
  std::optional<nlohmann::json> Ask(const RoleCall& call);
  // Sends `calls` concurrently (CompleteAll), then retries each bad answer on its own.
  std::vector<std::optional<nlohmann::json>> AskAll(const std::vector<RoleCall>& calls);

  // Throws LoopStopped("interrupted") when the stop flag is set.
  void CheckStop() const;
  // Per-role counters, by role name.
  std::map<std::string, RoleStats> stats() const;
  // Requests sent so far.
  int64_t model_calls() const;
  // The limit on requests per run; <= 0: unlimited.
  int max_model_calls() const { return max_model_calls_; }
  Trace& trace() { return trace_; }
  ChatModel& model() { return model_; }
  // Calls that carry an image go to `vision` (a VLM) instead of the text model; the budget is
  // shared. `vision` must outlive the context.
  void SetVisionModel(ChatModel& vision) { vision_ = &vision; }
  // The model a call is sent to.
  ChatModel& ModelFor(const RoleCall& call) { return !call.png.empty() && vision_ ? *vision_ : model_; }

 private:
  ChatRequest BuildRequest(const RoleCall& call) const;
  // Reserves `n` requests of the budget; throws LoopStopped when they do not fit.
  void Reserve(int n);
  // Checks one answer; "" when usable.
  std::string Judge(const RoleCall& call, const ChatResponse& response) const;
  // Records one attempt in the counters and the trace; `last`: no attempt follows it.
  void Record(const RoleCall& call, int attempt, const ChatResponse* response,
              const std::string& error, const std::optional<nlohmann::json>& parsed, bool last);
  // Continues `call` after a bad first answer: attempts 1..retries.
  std::optional<nlohmann::json> Retry(const RoleCall& call, ChatRequest request,
                                      const ChatResponse& last, std::string error);

  ChatModel& model_;
  ChatModel* vision_ = nullptr;
  Trace& trace_;
  int max_model_calls_;
  const std::atomic<bool>* stop_;
  mutable std::mutex mutex_;
  int64_t model_calls_ = 0;
  std::map<std::string, RoleStats> stats_;
};

}  // namespace replan
