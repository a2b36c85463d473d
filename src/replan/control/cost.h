// Cost terms compiled from a reward program, evaluated on mjData without allocating.
//
// Each term is weight * smooth_l2(residual), smooth_l2(r) = sqrt(|r|^2 + q^2) - q, with
// q = 0.01 for distances (m) and 0.003 for joint fractions (rad or m).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "replan/control/reward_program.h"
#include "replan/sim/scene.h"

namespace replan {

// Terms the controller adds on its own to make a program's request physically achievable (see
// control/carry/carry.h).
enum class Shaping {
  kNone,              // a term the program asked for
  kCarryClearance,    // a carried object stays above its target until it is over it
  kCarryEntry,        // a carried object lines up with the way its target part is entered
  kCarryEntryGate,    // one held from the side stays out of the opening until lined up
  kReachFromAbove,    // the palm stays above a box it grasps from above until nearly over it
  kCarryLift,         // an object taken away, held from above, travels lifted
  kCarryOverSupport,  // an object taken away, held from above, stays over what it stood on
};

struct CostTerm {
  TermKind kind = TermKind::kMinimizeDistance;
  Shaping shaping = Shaping::kNone;
  std::string label;       // e.g. minimize_l2_distance_reward(palm, mug)
  PointRef a, b;           // points (distance terms), objects' bodies (lift, stack)
  bool b_fixed = false;    // distance terms: b is the world point fixed_b instead of a PointRef
  std::array<double, 3> fixed_b{};  // m, world frame
  int qpos_adr = -1;       // joint address (joint fraction), first finger (gripper)
  double target = 0;       // joint value (rad or m), distance (m), height (m), or fraction
  // Joint fraction 0 or 1 (fully closed, fully open): the sign of the direction in which a
  // joint past the target still meets it (+1: larger values); 0 for a fraction in between.
  int past_target_ok = 0;
  double stack_offset_m = 0;  // a's centre above b's centre when stacked
  double near_m = 0, far_m = 0;  // shaping: the distances over which a shaping term fades
  // kReachFromAbove: the offset is measured along the palm's axes (a is the palm), fading over
  // near_m..far_m across the fingers' closing axis and along_near_m..along_far_m along their width.
  bool palm_axes = false;
  double along_near_m = 0, along_far_m = 0;
  int support_geom = -1;         // kCarryOverSupport: the box geom whose top the object stays over
  double weight = 1;
  double smoothing = 0.01; // q of the smooth-L2 norm
  bool primary = false;
};

// Names the program may use, from the scene's catalogue.
ProgramNames NamesOf(const Scene& scene);

class Cost {
 public:
  // Compiles a validated program against the scene; `d` is the state the program starts from
  // (for targets relative to it: unset push distances and lift heights).
  static Cost Compile(const RewardProgram& program, const Scene& scene, const mjData* d);

  // Adds a term that is not part of the program (e.g. the retract pose); returns its index.
  int AddTerm(CostTerm term);

  // Total weighted cost; writes each term's cost into `per_term` when it is not null.
  double Evaluate(const mjData* d, double* per_term = nullptr) const;
  // Cost of one term.
  double TermCost(const mjData* d, int index) const;
  // Cost of the primary term, or the total when there is none.
  double PrimaryCost(const mjData* d) const;

  const std::vector<CostTerm>& terms() const { return terms_; }
  std::vector<CostTerm>& mutable_terms() { return terms_; }
  int primary_index() const { return primary_index_; }
  double total_weight() const;
  // True when no state can make the cost negative: every weight is >= 0 and every term's
  // smooth norm is >= 0 even at a zero residual (sqrt(q^2) - q, as rounded). The planner relies
  // on it to abandon rollouts early.
  bool NonNegative() const;
  // A term's cost without its weight.
  double UnweightedTermCost(const mjData* d, int index) const;

 private:
  const Scene* scene_ = nullptr;
  std::vector<CostTerm> terms_;
  int primary_index_ = -1;
};

// A term about the scene alone (an articulation's joint, where an object is), not about the
// robot's own hand: the retract after a program leaves the hand's targets behind by design, but
// must leave these as the program left them.
bool AboutTheSceneAlone(const CostTerm& t);

// Where a point is in `d` (a site's or a body's position).
const mjtNum* PointPosition(const mjData* d, const PointRef& p);

// sqrt(|r|^2 + q^2) - q.
double SmoothL2(const double* residual, int n, double q);

// The horizontal unit direction (ax, ay) in which the part `p` is entered, when its catalogue
// entry declares one that is not (nearly) vertical.
bool HorizontalEntry(const mjData* d, const PointRef& p, double* ax, double* ay);

// How far the point `t.a` is past the edge of the box `t.support_geom`'s top along the box's
// x (axis 0) or y (axis 1) axis, horizontally; negative inside.
double SupportOverhang(const Scene& scene, const mjData* d, const CostTerm& t, int axis);

}  // namespace replan
