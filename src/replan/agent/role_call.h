// What every LLM role shares: one structured model call with bounded retries on bad output and a
// trace event per attempt. The run's budget, stop flag, per-role counters and trace are the
// RunContext's; this adds only what is particular to language models.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "replan/agent/prompt.h"
#include "replan/agent/run_context.h"
#include "replan/agent/trace.h"
#include "replan/llm/chat_model.h"

namespace replan {

// One structured call of a role.
struct RoleCall {
  std::string role;                              // "planner", "perceiver", ... (the request tag)
  const PromptTemplate* prompt = nullptr;        // the template to fill
  std::map<std::string, std::string> values;     // placeholder values
  nlohmann::json inputs;                         // what the trace records as inputs
  std::string schema_name;                       // JsonSchema name
  nlohmann::json schema;                         // the answer's JSON schema
  std::string png;                               // optional image sent after the text
  std::vector<std::string> more_pngs;            // further images, sent after `png`
  int retries = 2;                               // extra attempts after bad output
  int max_tokens = 1024;                         // answer length limit
  double temperature = 0.0;                      // sampling temperature
  // Extra checks on a schema-valid answer: "" when fine, else what to tell the model.
  std::function<std::string(const nlohmann::json&)> check;
};

class RoleContext {
 public:
  // Model calls reserve `run`'s budget, count in its per-role stats and write to its trace;
  // `run` must outlive the context.
  RoleContext(ChatModel& model, RunContext& run);

  // Sends `call`, validates the answer against its schema and `check`, and on bad output asks
  // again (with the error) up to `call.retries` times. Returns the answer, or nullopt after a
  // clear failure event in the trace. Throws LoopStopped at the budget or a stop (also one
  // that comes while the model is answering), and LoopStopped(kModelUnreachable) when the
  // model cannot be reached (the call, or every call of a batch, failed with a connection
  // error, a timeout, the deadline, 5xx or 429 after the client's own retries).
  std::optional<nlohmann::json> Ask(const RoleCall& call);
  // Sends `calls` concurrently (CompleteAll), then retries each bad answer on its own.
  std::vector<std::optional<nlohmann::json>> AskAll(const std::vector<RoleCall>& calls);

  RunContext& run() { return run_; }
  Trace& trace() { return run_.trace(); }
  ChatModel& model() { return model_; }
  // Calls that carry an image go to `vision` (a VLM) instead of the text model; the budget is
  // shared. `vision` must outlive the context.
  void SetVisionModel(ChatModel& vision) { vision_ = &vision; }
  // The model a call is sent to.
  ChatModel& ModelFor(const RoleCall& call) { return !call.png.empty() && vision_ ? *vision_ : model_; }

 private:
  ChatRequest BuildRequest(const RoleCall& call) const;
  // Checks one answer; "" when usable.
  std::string Judge(const RoleCall& call, const ChatResponse& response) const;
  // Records one attempt in the counters and the trace; `last`: no attempt follows it;
  // `chat_error`: the model client's error when no answer came. The client's HTTP retries
  // count in the run's budget and the role's calls.
  void Record(const RoleCall& call, int attempt, const ChatResponse* response,
              const std::string& error, const std::optional<nlohmann::json>& parsed, bool last,
              const ChatError* chat_error = nullptr);
  // Continues `call` after a bad first answer: attempts 1..retries.
  std::optional<nlohmann::json> Retry(const RoleCall& call, ChatRequest request,
                                      const ChatResponse& last, std::string error);

  ChatModel& model_;
  ChatModel* vision_ = nullptr;
  RunContext& run_;
};

}  // namespace replan
