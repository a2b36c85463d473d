// A piecewise policy over the planning horizon: knots at evenly spaced times, each an Action.
#pragma once

#include <vector>

#include "replan/sim/arm_controller.h"

namespace replan {

enum class SplineKind { kZero, kLinear, kCubic };

// Parses "zero" | "linear" | "cubic"; throws InputError listing the valid kinds.
SplineKind ParseSplineKind(const std::string& name);
const char* SplineKindName(SplineKind kind);

class SplinePolicy {
 public:
  SplinePolicy() = default;
  SplinePolicy(SplineKind kind, int num_knots, double horizon_s);

  // Every knot holds `action`, the first at `start_time`.
  void Hold(const Action& action, double start_time);
  // Re-samples `previous` at this policy's knot times starting from `start_time` (warm start).
  void ResampleFrom(const SplinePolicy& previous, double start_time);
  // The action at time `t` (clamped to the first/last knot outside the horizon).
  Action Evaluate(double t) const;

  int num_knots() const { return num_knots_; }
  double start_time() const { return start_time_; }
  double knot_spacing() const { return spacing_; }
  double* knot(int k) { return knots_.data() + k * kActionDim; }
  const double* knot(int k) const { return knots_.data() + k * kActionDim; }
  // Copies the knot values (not kind or sizes) from another policy of the same shape.
  void CopyKnotsFrom(const SplinePolicy& other);
  void set_start_time(double t) { start_time_ = t; }

 private:
  SplineKind kind_ = SplineKind::kLinear;
  int num_knots_ = 0;
  double spacing_ = 0;
  double start_time_ = 0;
  std::vector<double> knots_;  // num_knots x kActionDim, allocated once
};

}  // namespace replan
