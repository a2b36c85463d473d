// What a motion reports while it runs: progress per control step and the World after each.
#pragma once

#include <chrono>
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

// Wall-clock seconds since `start` (the denominator of a progress report's real-time factor).
inline double WallSecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace replan
