#include "replan/control/stop_rule.h"

#include <algorithm>
#include <limits>

namespace replan {

bool ProgressMonitor::Add(double primary, double total) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  best_primary_.push_back(std::min(best_primary_.empty() ? kInf : best_primary_.back(), primary));
  best_total_.push_back(std::min(best_total_.empty() ? kInf : best_total_.back(), total));
  const int step = steps() - 1;
  if (step + 1 < rule_.min_steps || step < rule_.window) return false;
  const int then = step - rule_.window;
  if (best_primary_[then] - best_primary_[step] >= rule_.min_improvement) return false;
  if (rule_.min_total_improvement > 0 &&
      best_total_[then] - best_total_[step] >= rule_.min_total_improvement) {
    return false;
  }
  return true;
}

}  // namespace replan
