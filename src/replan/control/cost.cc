#include "replan/control/cost.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "replan/sim/frames.h"
#include "replan/sim/robot.h"

namespace replan {
namespace {

constexpr double kDistanceSmoothing = 0.01;
constexpr double kJointSmoothing = 0.003;
// An unset push distance means "the current distance plus this" (m).
constexpr double kDefaultPushDistance = 0.3;

std::string Label(const RewardTerm& t) {
  std::string out = std::string(TermFunctionName(t.kind)) + "(";
  if (!t.a.empty()) out += t.a;
  if (!t.b.empty()) out += ", " + t.b;
  if (t.has_value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%g", t.a.empty() ? "" : ", ", t.value);
    out += buf;
  }
  return out + ")";
}

PointRef MustFindPoint(const Scene& scene, const std::string& name) {
  auto p = scene.FindPoint(name);
  if (!p) throw std::invalid_argument("cost: unknown point '" + name + "'");
  return *p;
}

}  // namespace

bool AboutTheSceneAlone(const CostTerm& t) {
  if (t.kind == TermKind::kGripper) return false;
  auto on_robot = [](const PointRef& p) { return p.id >= 0 && p.object < 0; };
  return !on_robot(t.a) && (t.b_fixed || !on_robot(t.b));
}

const mjtNum* PointPosition(const mjData* d, const PointRef& p) {
  return p.kind == PointRef::Kind::kSite ? d->site_xpos + 3 * p.id : d->xpos + 3 * p.id;
}

double SmoothL2(const double* residual, int n, double q) {
  double sq = 0;
  for (int i = 0; i < n; ++i) sq += residual[i] * residual[i];
  return std::sqrt(sq + q * q) - q;
}

ProgramNames NamesOf(const Scene& scene) {
  return {scene.PointNames(), scene.ArticulationNames(), scene.ObjectNames()};
}

Cost Cost::Compile(const RewardProgram& program, const Scene& scene, const mjData* d) {
  Cost cost;
  cost.scene_ = &scene;
  for (const RewardTerm& t : program.terms) {
    CostTerm c;
    c.kind = t.kind;
    c.label = Label(t);
    c.primary = t.primary;
    c.smoothing = kDistanceSmoothing;
    switch (t.kind) {
      case TermKind::kMinimizeDistance:
        c.a = MustFindPoint(scene, t.a);
        c.b = MustFindPoint(scene, t.b);
        break;
      case TermKind::kMaximizeDistance: {
        c.a = MustFindPoint(scene, t.a);
        c.b = MustFindPoint(scene, t.b);
        if (t.has_value) {
          c.target = t.value;
        } else {
          const mjtNum *pa = PointPosition(d, c.a), *pb = PointPosition(d, c.b);
          c.target = mju_dist3(pa, pb) + kDefaultPushDistance;
        }
        break;
      }
      case TermKind::kJointFraction: {
        const Articulation* art = scene.FindArticulation(t.a);
        if (!art) throw std::invalid_argument("cost: unknown articulation '" + t.a + "'");
        c.qpos_adr = art->qpos_adr;
        c.target = art->closed + t.value * (art->open - art->closed);
        // All the way open (or closed) asks for at least the declared position: a joint that
        // goes on past it the same way (a lever falling to the end of its range under its own
        // weight, a door swung wider) has not undone it.
        if (t.value >= 1) c.past_target_ok = art->open > art->closed ? 1 : -1;
        if (t.value <= 0) c.past_target_ok = art->open > art->closed ? -1 : 1;
        c.smoothing = kJointSmoothing;
        break;
      }
      case TermKind::kLift: {
        c.a = MustFindPoint(scene, t.a);
        c.target = PointPosition(d, c.a)[2] + t.value;
        break;
      }
      case TermKind::kStack: {
        c.a = MustFindPoint(scene, t.a);
        c.b = MustFindPoint(scene, t.b);
        const SceneObject* oa = scene.FindObject(t.a);
        const SceneObject* ob = scene.FindObject(t.b);
        c.stack_offset_m = (oa ? oa->half_extents[2] : 0) + (ob ? ob->half_extents[2] : 0);
        break;
      }
      case TermKind::kGripper:
        c.qpos_adr = scene.robot().finger_qpos_adr[0];
        c.target = t.value * scene.robot().finger_open_m;
        c.smoothing = kJointSmoothing;
        break;
    }
    cost.terms_.push_back(std::move(c));
  }
  cost.primary_index_ = program.primary_index;
  return cost;
}

// The horizontal unit direction in which the part `p` is entered, when its catalogue entry
// declares one that is not (nearly) vertical.
bool HorizontalEntry(const mjData* d, const PointRef& p, double* ax, double* ay) {
  if (p.part == nullptr || !p.part->has_enter() || p.kind != PointRef::Kind::kSite) return false;
  const mjtNum* rot = d->site_xmat + 9 * p.id;
  const auto& e = p.part->enter_axis;
  const double x = rot[0] * e[0] + rot[1] * e[1] + rot[2] * e[2];
  const double y = rot[3] * e[0] + rot[4] * e[1] + rot[5] * e[2];
  const double n = std::hypot(x, y);
  if (n < 0.5) return false;
  *ax = x / n, *ay = y / n;
  return true;
}

// How far the point `t.a` is past the edge of the box `t.support_geom`'s top along the box's
// x (axis 0) or y (axis 1) axis, horizontally; negative inside.
double SupportOverhang(const Scene& scene, const mjData* d, const CostTerm& t, int axis) {
  const mjtNum* pa = PointPosition(d, t.a);
  const mjtNum* c = d->geom_xpos + 3 * t.support_geom;
  const mjtNum* rot = d->geom_xmat + 9 * t.support_geom;
  const double along = (pa[0] - c[0]) * rot[axis] + (pa[1] - c[1]) * rot[3 + axis];
  return std::abs(along) - scene.model()->geom_size[3 * t.support_geom + axis];
}

int Cost::AddTerm(CostTerm term) {
  terms_.push_back(std::move(term));
  return static_cast<int>(terms_.size()) - 1;
}

// Where the term's point a stands from its target b along b's horizontal way in (negative
// before it) and across it; false when b declares no horizontal way in.
static bool OffsetAlongWayIn(const mjData* d, const CostTerm& t, double* along,
                             double* across) {
  double ax, ay;
  if (!HorizontalEntry(d, t.b, &ax, &ay)) return false;
  const mjtNum *pa = PointPosition(d, t.a), *pb = PointPosition(d, t.b);
  const double dx = pa[0] - pb[0], dy = pa[1] - pb[1];
  *along = dx * ax + dy * ay;
  *across = -dx * ay + dy * ax;
  return true;
}

// 1 within `near` of zero distance, 0 beyond `far`, linear between.
static double Fade(double distance, double near, double far) {
  if (distance <= near) return 1;
  if (distance >= far) return 0;
  return (far - distance) / (far - near);
}

double Cost::TermCost(const mjData* d, int index) const {
  const CostTerm& t = terms_[index];
  return t.weight == 0 ? 0 : t.weight * UnweightedTermCost(d, index);
}

double Cost::UnweightedTermCost(const mjData* d, int index) const {
  const CostTerm& t = terms_[index];
  double r[3] = {0, 0, 0};
  int n = 1;
  if (t.shaping == Shaping::kCarryEntry) {
    // The object's offset from the target across the way in, in the horizontal plane, while it
    // is still in front of the target along the way in (more than near_m before it).
    double along, across;
    if (!OffsetAlongWayIn(d, t, &along, &across) || along > -t.near_m) return 0;
    r[0] = across;
    return SmoothL2(r, 1, t.smoothing);
  }
  if (t.shaping == Shaping::kCarryEntryGate) {
    // How far the object is past `target` before the target along the way in while it is off
    // that way by more than near_m (fully from far_m).
    double along, across;
    if (!OffsetAlongWayIn(d, t, &along, &across)) return 0;
    const double off = 1 - Fade(std::abs(across), t.near_m, t.far_m);
    r[0] = off * std::max(0.0, along + t.target);
    return SmoothL2(r, 1, t.smoothing);
  }
  if (t.shaping == Shaping::kReachFromAbove) {
    // The palm's height under `target` above the object, while it is horizontally away from it
    // by more than near_m..far_m. With palm_axes the offset is measured along the palm's axes:
    // across the fingers' closing axis (the palm's y) against near_m..far_m, along the fingers'
    // width (the palm's x) against along_near_m..along_far_m.
    const mjtNum *pa = PointPosition(d, t.a), *pb = PointPosition(d, t.b);
    const double dx = pa[0] - pb[0], dy = pa[1] - pb[1];
    double over = Fade(std::hypot(dx, dy), t.near_m, t.far_m);
    if (t.palm_axes) {
      const AxesOffset off = HorizontalOffsetAlongAxes(d->site_xmat + 9 * t.a.id, dx, dy);
      over = Fade(off.y, t.near_m, t.far_m) * Fade(off.x, t.along_near_m, t.along_far_m);
    }
    r[0] = (1 - over) * std::max(0.0, pb[2] + t.target - pa[2]);
    return SmoothL2(r, 1, t.smoothing);
  }
  if (t.shaping == Shaping::kCarryOverSupport) {
    // How far the object's centre is past the edges of the box's top shrunk by `target`.
    for (int axis = 0; axis < 2; ++axis) {
      r[axis] = std::max(0.0, SupportOverhang(*scene_, d, t, axis) + t.target);
    }
    return SmoothL2(r, 2, t.smoothing);
  }
  if (t.shaping == Shaping::kCarryLift) {
    // The object's height under `target` above where it started.
    r[0] = std::max(0.0, t.fixed_b[2] + t.target - PointPosition(d, t.a)[2]);
    return SmoothL2(r, 1, t.smoothing);
  }
  if (t.shaping == Shaping::kCarryClearance) {
    const mjtNum *pa = PointPosition(d, t.a), *pb = PointPosition(d, t.b);
    const double dx = pa[0] - pb[0], dy = pa[1] - pb[1];
    double horizontal = std::hypot(dx, dy);
    double ax, ay;
    if (HorizontalEntry(d, t.b, &ax, &ay)) {
      // Entered from the side: the distance to the way in behind the target, so the object
      // comes down only once through the opening. Fading on the straight distance, an object
      // carried in comes down while still at the opening's front edge, catches on it and is
      // scraped out of the hand.
      const double before = std::max(0.0, -(dx * ax + dy * ay));
      horizontal = std::hypot(before, -dx * ay + dy * ax);
    }
    const double away = 1 - Fade(horizontal, t.near_m, t.far_m);
    r[0] = away * std::max(0.0, pb[2] + t.target - pa[2]);
    return SmoothL2(r, 1, t.smoothing);
  }
  switch (t.kind) {
    case TermKind::kMinimizeDistance: {
      mju_sub3(r, PointPosition(d, t.a), t.b_fixed ? t.fixed_b.data() : PointPosition(d, t.b));
      n = 3;
      break;
    }
    case TermKind::kMaximizeDistance:
      r[0] = std::max(0.0, t.target - mju_dist3(PointPosition(d, t.a), PointPosition(d, t.b)));
      break;
    case TermKind::kJointFraction:
      r[0] = d->qpos[t.qpos_adr] - t.target;
      if (r[0] * t.past_target_ok > 0) r[0] = 0;
      break;
    case TermKind::kGripper:
      r[0] = d->qpos[t.qpos_adr] - t.target;
      break;
    case TermKind::kLift:
      r[0] = std::max(0.0, t.target - PointPosition(d, t.a)[2]);
      break;
    case TermKind::kStack: {
      mju_sub3(r, PointPosition(d, t.a), PointPosition(d, t.b));
      r[2] -= t.stack_offset_m;
      n = 3;
      break;
    }
  }
  return SmoothL2(r, n, t.smoothing);
}

double Cost::Evaluate(const mjData* d, double* per_term) const {
  double total = 0;
  for (int i = 0; i < static_cast<int>(terms_.size()); ++i) {
    double c = TermCost(d, i);
    if (per_term) per_term[i] = c;
    total += c;
  }
  return total;
}

double Cost::PrimaryCost(const mjData* d) const {
  return primary_index_ >= 0 ? TermCost(d, primary_index_) : Evaluate(d);
}

bool Cost::NonNegative() const {
  for (const auto& t : terms_) {
    if (!(t.weight >= 0) || !(t.smoothing >= 0) || std::sqrt(t.smoothing * t.smoothing) < t.smoothing) {
      return false;
    }
  }
  return true;
}

double Cost::total_weight() const {
  double w = 0;
  for (const auto& t : terms_) w += t.weight;
  return w;
}

}  // namespace replan
