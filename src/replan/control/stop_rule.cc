#include "replan/control/stop_rule.h"

#include <algorithm>
#include <limits>

namespace replan {

ProgressMonitor::ProgressMonitor(const StopRule& rule) : rule_(rule) {
  rule_.window = std::max(rule_.window, 0);
  best_primary_.assign(rule_.window + 1, std::numeric_limits<double>::infinity());
  best_total_ = best_primary_;
}

bool ProgressMonitor::Add(double primary, double total) {
  const int slots = rule_.window + 1;
  const int step = steps_++;
  const int now = step % slots;
  const int before = (step + slots - 1) % slots;  // infinity before the first step
  best_primary_[now] = std::min(best_primary_[before], primary);
  best_total_[now] = std::min(best_total_[before], total);
  if (step + 1 < rule_.min_steps || step < rule_.window) return false;
  const int then = (step + 1) % slots;  // step - window
  if (best_primary_[then] - best_primary_[now] >= rule_.min_improvement) return false;
  if (rule_.min_total_improvement > 0 &&
      best_total_[then] - best_total_[now] >= rule_.min_total_improvement) {
    return false;
  }
  return true;
}

}  // namespace replan
