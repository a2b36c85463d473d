// What one agent run shares, whatever implements its roles: the trace, the stop flag, the budget
// of role requests and per-role counters. The loop and every role backend (language model or
// offline reasoner) record through it; it knows no model.
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "replan/agent/trace.h"

namespace replan {

// Thrown when a run limit is reached, a stop was asked or the model cannot be reached; the loop
// ends at the next event boundary with this reason ("interrupted", "model call limit", "motion
// call limit", "model unreachable") and, for the last, the model's last error as the detail.
class LoopStopped : public std::runtime_error {
 public:
  explicit LoopStopped(const std::string& reason, std::string detail = "")
      : std::runtime_error(reason), detail_(std::move(detail)) {}
  // What caused the stop beyond its reason (the last transport error); "" when nothing.
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_;
};

// The stop reason of a run whose model could not be reached (connection, timeout, deadline, 5xx
// or 429 after the client's retries).
inline constexpr const char* kModelUnreachable = "model unreachable";

// Counters of one role.
struct RoleStats {
  int64_t calls = 0;          // requests made (each HTTP retry and each repair counts)
  int64_t failures = 0;       // role calls that gave no usable answer after all retries
  int64_t input_tokens = 0;   // 0 for the offline backend
  int64_t output_tokens = 0;
  double cost_usd = 0;
  double latency_s = 0;       // wall time spent in the role's calls
};

class RunContext {
 public:
  // `max_role_calls` <= 0: unlimited. `stop` may be null.
  RunContext(Trace& trace, int max_role_calls = 0, const std::atomic<bool>* stop = nullptr);

  // Throws LoopStopped("interrupted") when the stop flag is set.
  void CheckStop() const;
  // Reserves `n` requests of the budget; throws LoopStopped("model call limit") when they do
  // not fit, or LoopStopped("interrupted") after a stop.
  void Reserve(int n);
  // Counts `n` requests that were made beyond those reserved (the model client's HTTP retries),
  // so that the budget holds every request sent; the next Reserve sees them.
  void CountExtra(int n);
  // Adds `delta` to role `role`'s counters.
  void Add(const std::string& role, const RoleStats& delta);

  // Per-role counters, by role name.
  std::map<std::string, RoleStats> stats() const;
  // Requests reserved so far.
  int64_t role_calls() const;
  // The limit on requests per run; <= 0: unlimited.
  int max_role_calls() const { return max_role_calls_; }
  Trace& trace() { return trace_; }

 private:
  Trace& trace_;
  int max_role_calls_;
  const std::atomic<bool>* stop_;
  mutable std::mutex mutex_;
  int64_t role_calls_ = 0;
  std::map<std::string, RoleStats> stats_;
};

}  // namespace replan
