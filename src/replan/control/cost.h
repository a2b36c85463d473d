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
#include "replan/sim/servo.h"

namespace replan {

// Terms the controller adds on its own to make a program's request physically achievable.
enum class Shaping {
  kNone,              // a term the program asked for
  kCarryClearance,    // a carried object stays above its target until it is over it
  kCarryEntry,        // a carried object lines up with the way its target part is entered
  kReachFromAbove,    // the palm stays above a box it grasps from above until nearly over it
  kCarryLift,         // an object taken away, held from above, travels lifted
  kCarryOverSupport,  // an object taken away, held from above, stays over what it stood on
};

// How near the palm comes to a box's middle along the fingers' width before they close on it
// from above (m): the default of MotionSettings::carry_grasp_distance_m, and of the open hand's
// floor along that width (Cost::grasp), which the motion controller sets from the setting.
inline constexpr double kGraspDistance = 0.012;

// The tuned numbers of the carry's shaping terms and of the open hand's descent onto a box (see
// Cost::AddCarryShaping and Cost::grasp); MotionSettings::shaping holds the controller's. What
// set each default is in docs/motion.md ("Why the tuned constants have their values").
struct CarryShapingSettings {
  // An object brought to a point stays clearance_m above the target (m) until it is within
  // clearance_near_m..clearance_far_m of it horizontally (the term fades over that band), so it
  // comes down onto the target from above instead of being pushed along at the target's height.
  double clearance_m = 0.07;
  double clearance_near_m = 0.04;
  double clearance_far_m = 0.10;
  // An object taken away and grasped from above travels this far above its start height (m):
  // lifted, it hangs from the grip instead of being dragged and turned about it, and the hand
  // lets it go from there.
  double lift_m = 0.03;
  // An object within this distance (m) before a target part along the part's declared way in is
  // through the opening: the entry term lines it up with the way in until then, and the
  // clearance term, measured to the way in, lets it down only from there (fully from half of it).
  double entry_through_m = 0.05;
  // A box grasped by its body is reached from above: the palm stays at least the box's half
  // height, the fingertips' reach below the palm and reach_clearance_m (m) above the box's
  // origin until it is within reach_near_m..reach_far_m of it horizontally, so the fingers come
  // down around the box rather than beside it (level with it and beside it, nearer costs a push
  // and higher costs distance).
  double reach_clearance_m = 0.015;
  double reach_near_m = 0.015;
  double reach_far_m = 0.04;
  // A box with less room than this (m) beside both pairs of its faces at the start stands between
  // walls (Carry::walled): a hand that comes down off its middle there cannot slide off a face a
  // finger lands on, so it is reached more strictly.
  double walled_room_m = 0.05;
  // Between walls the reach term fades along the fingers' width (the palm's x) over this band
  // (m); across their closing axis over descend_within_fraction..1 of the open fingers'
  // clearance of the faces.
  double reach_along_near_m = 0.015;
  double reach_along_far_m = 0.04;
  // Between walls the fingers also close once the palm is over the box and low enough that the
  // open pads reach this far down its faces (m): the hand's body meets the walls before the palm
  // is at the box's centre.
  double grip_depth_m = 0.02;
  // The open hand comes down on a box (the servo's floor, HandMode::descend_within_y_m) only
  // while the palm is within this fraction of the open fingers' clearance of its faces off its
  // middle along the fingers' closing axis: farther off, a pad lands on the box's top edge.
  double descend_within_fraction = 0.4;
  // On open ground the open hand's floor rises this much per metre the palm is off a box's middle
  // beyond what lets it down (HandMode::descend_slope): a funnel, so a palm nearer the middle is
  // also lower and the planner sees that centring gets it nearer. 0: a step.
  double descend_slope = 1.0;
  // How far behind a grasp frame from the side the open palm waits while it turns to it (m)
  // (HandMode::frame_standoff_m): the fingertips, 1.5 cm ahead of the palm, stay 4.5 cm off the
  // part.
  double frame_standoff_m = 0.06;
  // The room beside a box's two pairs of faces must differ by more than this (m) for the grasp to
  // close on the roomier pair instead of the pair the carry's direction prefers.
  double room_difference_m = 0.005;
};

// A program term that brings a movable object to a point (or away from one) while another
// sends the palm to the object or one of its parts: the motion controller stages it (reach,
// grasp, carry) by re-weighting these terms and fixing the gripper's command.
struct Carry {
  int object = -1;          // index into Scene::objects()
  int palm_term = -1;       // palm -> object (or its part)
  int carry_term = -1;      // object -> target (minimised or maximised)
  int clearance_term = -1;  // kCarryClearance; -1 when the object is taken away from a point
  int entry_term = -1;      // kCarryEntry; -1 unless the target part declares its way in
  int reach_term = -1;      // kReachFromAbove; -1 unless the palm goes to a box's body that
                            // fits between the fingers
  int lift_term = -1;       // kCarryLift; -1 unless the object is taken away, grasped from above
  int support_term = -1;    // kCarryOverSupport; as lift_term, and it stood on a box that is not
                            // what it is taken away from
  // With a reach term: the box stood between walls at the start (scene geoms near both pairs of
  // its faces), so the open hand comes down on it only over it (see Cost::grasp).
  bool walled = false;
  // When walled: the palm's height above the box's origin (m) below which the open pads overlap
  // its faces by CarryShapingSettings::grip_depth_m; 0 otherwise.
  double grip_height_m = 0;
};

// Which of the object's horizontal box extents fit between the open fingers with 1 cm to spare:
// bit 0 its x extent, bit 1 its y extent; 0 when neither does.
int FitsBetweenFingers(const Scene& scene, const SceneObject& o);

struct CostTerm {
  TermKind kind = TermKind::kMinimizeDistance;
  Shaping shaping = Shaping::kNone;
  std::string label;       // e.g. minimize_l2_distance_reward(palm, mug)
  PointRef a, b;           // points (distance terms), objects' bodies (lift, stack)
  bool b_fixed = false;    // distance terms: b is the world point fixed_b instead of a PointRef
  std::array<double, 3> fixed_b{};  // m, world frame
  int qpos_adr = -1;       // joint address (joint fraction), first finger (gripper)
  double target = 0;       // joint value (rad or m), distance (m), height (m), or fraction
  double stack_offset_m = 0;  // a's centre above b's centre when stacked
  double near_m = 0, far_m = 0;  // shaping: the distances over which a shaping term fades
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
  // Finds the first program term that brings a movable object to a point, or away from one,
  // while the palm is sent to that object or a part of it; for one brought to a point, adds a
  // clearance term: the object stays `settings.clearance_m` above the target until within
  // `clearance_near_m`..`clearance_far_m` of it horizontally; when the target part declares the
  // way it is entered (`enter:` in the catalogue), an entry term: until the object is through
  // the opening, its horizontal offset across that way. For one taken away from a point and
  // grasped from above, given the state `start` the carry begins in, a lift term: it travels
  // `lift_m` above its start height (the hand lets it go from there); and when it stands on a
  // box (a table top) other than what it is taken away from, a support term: it stays over that
  // box's top (its centre inside the top's edges). For a box grasped by its body, a reach term
  // (see CarryShapingSettings). Keeps `settings` for grasp() and the terms' costs.
  // Returns whether there is such a carry (see carry()).
  bool AddCarryShaping(const Scene& scene, const mjData* start = nullptr,
                       const CarryShapingSettings& settings = {});
  const Carry& carry() const { return carry_; }
  // A term's cost without its weight.
  double UnweightedTermCost(const mjData* d, int index) const;

  // How the hand is oriented for this cost: the target part's frame when it declares one (for a
  // carried object's part whose frame points down: top-down with the frame's yaw in the body);
  // for a carry of an object whose box fits between the open fingers, top-down across its
  // faces; otherwise top-down with a free yaw. Given the state `d`, a carry across a box's
  // faces prefers the face yaw whose fingers close along the carry's horizontal direction, so
  // the hand's long side leads (see docs/motion.md). An open hand comes down on a box along
  // the fingers' width only within `grasp_distance_m` of its middle (as near as they close).
  HandMode grasp(const mjData* d = nullptr, double grasp_distance_m = kGraspDistance) const;

 private:
  const Scene* scene_ = nullptr;
  std::vector<CostTerm> terms_;
  int primary_index_ = -1;
  int grasp_frame_site_ = -1;  // the palm's target part when it declares a grasp frame
  Carry carry_;
  CarryShapingSettings shaping_;  // as given to AddCarryShaping
};

// Where a point is in `d` (a site's or a body's position).
const mjtNum* PointPosition(const mjData* d, const PointRef& p);

// sqrt(|r|^2 + q^2) - q.
double SmoothL2(const double* residual, int n, double q);

}  // namespace replan
