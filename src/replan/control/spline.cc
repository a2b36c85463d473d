#include "replan/control/spline.h"

#include <algorithm>
#include <cmath>

#include "replan/common/error.h"

namespace replan {

SplineKind ParseSplineKind(const std::string& name) {
  if (name == "zero") return SplineKind::kZero;
  if (name == "linear") return SplineKind::kLinear;
  if (name == "cubic") return SplineKind::kCubic;
  throw InputError("unknown spline '" + name + "'; valid: zero, linear, cubic");
}

const char* SplineKindName(SplineKind kind) {
  switch (kind) {
    case SplineKind::kZero: return "zero";
    case SplineKind::kLinear: return "linear";
    case SplineKind::kCubic: return "cubic";
  }
  return "?";
}

SplinePolicy::SplinePolicy(SplineKind kind, int num_knots, double horizon_s)
    : kind_(kind),
      num_knots_(std::max(1, num_knots)),
      spacing_(num_knots > 1 ? horizon_s / (num_knots - 1) : horizon_s),
      knots_(num_knots_ * kActionDim, 0.0) {}

void SplinePolicy::Hold(const Action& action, double start_time) {
  start_time_ = start_time;
  for (int k = 0; k < num_knots_; ++k) std::copy(action.begin(), action.end(), knot(k));
}

void SplinePolicy::ResampleFrom(const SplinePolicy& previous, double start_time) {
  start_time_ = start_time;
  for (int k = 0; k < num_knots_; ++k) {
    Action a = previous.Evaluate(start_time + k * spacing_);
    std::copy(a.begin(), a.end(), knot(k));
  }
}

void SplinePolicy::CopyKnotsFrom(const SplinePolicy& other) {
  std::copy(other.knots_.begin(), other.knots_.end(), knots_.begin());
  start_time_ = other.start_time_;
}

Action SplinePolicy::Evaluate(double t) const {
  Action out{};
  if (num_knots_ == 1) {
    std::copy(knot(0), knot(0) + kActionDim, out.begin());
    return out;
  }
  double s = (t - start_time_) / spacing_;
  if (s <= 0) s = 0;
  if (s >= num_knots_ - 1) s = num_knots_ - 1 - 1e-12;
  const int k = static_cast<int>(std::floor(s));
  const double u = s - k;
  const double* p0 = knot(k);
  const double* p1 = knot(k + 1);
  switch (kind_) {
    case SplineKind::kZero:
      std::copy(p0, p0 + kActionDim, out.begin());
      break;
    case SplineKind::kLinear:
      for (int i = 0; i < kActionDim; ++i) out[i] = (1 - u) * p0[i] + u * p1[i];
      break;
    case SplineKind::kCubic: {
      // Cubic Hermite with finite-difference (Catmull-Rom) slopes, one-sided at the ends.
      const double* pm = knot(std::max(k - 1, 0));
      const double* p2 = knot(std::min(k + 2, num_knots_ - 1));
      const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
      const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
      const bool first = k == 0, last = k + 2 > num_knots_ - 1;
      for (int i = 0; i < kActionDim; ++i) {
        const double m0 = first ? p1[i] - p0[i] : 0.5 * (p1[i] - pm[i]);
        const double m1 = last ? p1[i] - p0[i] : 0.5 * (p2[i] - p0[i]);
        out[i] = h00 * p0[i] + h10 * m0 + h01 * p1[i] + h11 * m1;
      }
      break;
    }
  }
  return out;
}

}  // namespace replan
