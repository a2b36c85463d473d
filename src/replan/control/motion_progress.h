// What a motion reports while it runs: progress per control step and the World after each.
#pragma once

#include <functional>

#include "replan/sim/world.h"

namespace replan {

// Per-control-step progress: step, primary cost, total cost, sim-time factor (sim s / wall s).
struct MotionProgress {
  int attempt = 0;
  int step = 0;
  double primary_cost = 0;
  double total_cost = 0;
  double realtime_factor = 0;
  bool retracting = false;
};
using ProgressFn = std::function<void(const MotionProgress&)>;
// Called with the World after every control step (e.g. to record video frames).
using FrameFn = std::function<void(const World&)>;

}  // namespace replan
