// When an attempt of a motion stops for lack of progress: the rule the motion controller applies
// every control step, and that a replay of recorded costs applies the same way.
#pragma once

#include <vector>

namespace replan {

struct StopRule {
  int min_steps = 500;            // an attempt may stop only after this many control steps
  int window = 200;               // ... and when over the last this-many steps
  double min_improvement = 0.01;  // ... the best primary cost fell by less than this
  // ... and the best total cost (what the planner minimises, under the weights of the moment)
  // fell by less than this; 0: the total is not looked at.
  double min_total_improvement = 0;
};

class ProgressMonitor {
 public:
  explicit ProgressMonitor(const StopRule& rule);

  // Adds one control step's primary and total cost; true when the attempt should stop.
  bool Add(double primary, double total);
  int steps() const { return steps_; }

 private:
  StopRule rule_;
  int steps_ = 0;
  // The best primary and total so far as they stood at each of the last window + 1 steps, at
  // index step % (window + 1): all the rule compares is now against a window ago.
  std::vector<double> best_primary_, best_total_;
};

}  // namespace replan
