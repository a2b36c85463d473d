#include "replan/agent/run_context.h"

namespace replan {

RunContext::RunContext(Trace& trace, int max_role_calls, const std::atomic<bool>* stop)
    : trace_(trace), max_role_calls_(max_role_calls), stop_(stop) {}

void RunContext::CheckStop() const {
  if (stop_ && stop_->load()) throw LoopStopped("interrupted");
}

void RunContext::Reserve(int n) {
  CheckStop();
  std::lock_guard<std::mutex> lock(mutex_);
  if (max_role_calls_ > 0 && role_calls_ + n > max_role_calls_) {
    throw LoopStopped("model call limit");
  }
  role_calls_ += n;
}

void RunContext::CountExtra(int n) {
  if (n <= 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  role_calls_ += n;
}

void RunContext::Add(const std::string& role, const RoleStats& delta) {
  std::lock_guard<std::mutex> lock(mutex_);
  RoleStats& s = stats_[role];
  s.calls += delta.calls;
  s.failures += delta.failures;
  s.input_tokens += delta.input_tokens;
  s.output_tokens += delta.output_tokens;
  s.cost_usd += delta.cost_usd;
  s.latency_s += delta.latency_s;
}

std::map<std::string, RoleStats> RunContext::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

int64_t RunContext::role_calls() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return role_calls_;
}

}  // namespace replan
