// The carry: a program term that brings a movable object to a point (or away from one) while
// another sends the palm to the object or one of its parts. CarryPlan finds it in a program's
// cost, adds the shaping terms that make it physically achievable, and says how the hand is held
// for the program (CarryStages then stages it control step by control step).
#pragma once

#include <mujoco/mujoco.h>

#include "replan/control/cost.h"
#include "replan/sim/scene.h"
#include "replan/sim/servo.h"

namespace replan {

// How near the palm comes to a box's middle along the fingers' width before they close on it
// from above (m): the default of CarryStageSettings::grasp_distance_m, and of the open hand's
// floor along that width (CarryPlan::grasp), which the motion controller sets from the setting.
inline constexpr double kGraspDistance = 0.012;

// The tuned numbers of the carry's shaping terms and of the open hand's descent onto a box (see
// CarryPlan and CarryPlan::grasp); MotionSettings::shaping holds the controller's. What
// set each default is in docs/motion.md ("Why the tuned constants have their values").
struct CarryShapingSettings {
  // An object brought to a point stays clearance_m above the target (m) until it is within
  // clearance_near_m..clearance_far_m of it horizontally (the term fades over that band), so it
  // comes down onto the target from above instead of being pushed along at the target's height.
  double clearance_m = 0.07;
  double clearance_near_m = 0.04;
  double clearance_far_m = 0.10;
  // An object stacked on another (stack_reward) travels with its bottom this far above the
  // other's top (m) until over the middle third of the other's top (its smaller half size).
  double stack_clearance_m = 0.03;
  // An object taken away and grasped from above travels this far above its start height (m):
  // lifted, it hangs from the grip instead of being dragged and turned about it, and the hand
  // lets it go from there.
  double lift_m = 0.03;
  // An object within this distance (m) before a target part along the part's declared way in is
  // through the opening: the entry term lines it up with the way in until then, and the
  // clearance term, measured to the way in, lets it down only from there (fully from half of it).
  double entry_through_m = 0.05;
  // Into a part entered from above (a bin, a drawer, a pot), the object's bottom stays this far
  // (m) above the target object's top (its bounding box, so the rim around the opening) until it
  // is over the opening, instead of clearance_m above the target: a rim higher than clearance_m
  // less the object's half height would stop it at the wall. Negative: no rim rule.
  double rim_clearance_m = 0.02;
  // Held from the side, the hand's body (about 0.2 m across the way in) follows the object
  // through the opening: the object stays entry_gate_margin_m beyond its own half size in front
  // of the target object's front (its bounding box along the way in) until it is within
  // entry_lined_up_m of the way in (the term fades out from twice that). Carried straight at
  // the target from off the way, the hand meets the opening's edge and holds the object there.
  // entry_lined_up_m 0: no gate.
  double entry_lined_up_m = 0.02;
  double entry_gate_margin_m = 0.02;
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
  // A target that declares a horizontal way in with less room than this above it (m, to the
  // nearest scene geom straight up) is reached from the side: a hand pointing down stands with
  // its wrist and forearm about 0.3 m above the palm, which a low cabinet's top stops at the
  // opening. The object is then held from behind along the way in, the approach axis tilted
  // down by side_pitch_rad so the wrist clears the surface the object stands on.
  double side_headroom_m = 0.3;
  double side_pitch_rad = 0.35;
  // The pitch is chosen per carry from side_pitch_rad up to side_pitch_max_rad (in
  // side_pitch_choices even steps): the one whose postures holding the object where it starts
  // and at the target leave the arm's joints the most room to their limits, with the arm
  // touching nothing there. Low and far, a shallow approach leaves the wrist at the end of its
  // range, where the hand cannot follow the planner across the way in. side_pitch_max_rad at or
  // below side_pitch_rad: always side_pitch_rad.
  double side_pitch_max_rad = 0.8;
  int side_pitch_choices = 4;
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
  int entry_gate_term = -1; // kCarryEntryGate; -1 unless also held from the side
  int reach_term = -1;      // kReachFromAbove; -1 unless the palm goes to a box's body that
                            // fits between the fingers
  int lift_term = -1;       // kCarryLift; -1 unless the object is taken away, grasped from above
  int support_term = -1;    // kCarryOverSupport; as lift_term, and it stood on a box that is not
                            // what it is taken away from
  // Held from the side along the target's way in (see CarryShapingSettings::side_headroom_m),
  // the approach's horizontal direction: no reach term then.
  bool from_side = false;
  double side_yaw_rad = 0;
  double side_pitch_rad = 0;  // the approach axis tilted down by this (chosen per carry)
  // With a reach term: the box stood between walls at the start (scene geoms near both pairs of
  // its faces), so the open hand comes down on it only over it (see CarryPlan::grasp).
  bool walled = false;
  // When walled: the palm's height above the box's origin (m) below which the open pads overlap
  // its faces by CarryShapingSettings::grip_depth_m; 0 otherwise.
  double grip_height_m = 0;
};

// The approach pitches a carry held from the side chooses among: side_pitch_choices even steps
// from side_pitch_rad to side_pitch_max_rad, or side_pitch_rad alone.
std::vector<double> SidePitches(const CarryShapingSettings& s);

// Which of the object's horizontal box extents fit between the open fingers with 1 cm to spare:
// bit 0 its x extent, bit 1 its y extent; 0 when neither does.
int FitsBetweenFingers(const Scene& scene, const SceneObject& o);

// The hand's strategy for one program, made once from its cost, the scene and the state it
// starts in.
class CarryPlan {
 public:
  // Finds the first program term of `cost` that brings a movable object to a point (or onto
  // another object's top, `stack_reward`), or away from one, while the palm is sent to that
  // object or a part of it; with `shape`, adds its
  // shaping terms to `cost`. For one brought to a point, a clearance term: the object stays
  // `settings.clearance_m` above the target until within `clearance_near_m`..`clearance_far_m`
  // of it horizontally; when the target part declares the way it is entered (`enter:` in the
  // catalogue), an entry term: until the object is through the opening, its horizontal offset
  // across that way. For one taken away from a point and grasped from above, given the state
  // `start` the carry begins in, a lift term: it travels `lift_m` above its start height (the
  // hand lets it go from there); and when it stands on a box (a table top) other than what it is
  // taken away from, a support term: it stays over that box's top (its centre inside the top's
  // edges). For a box grasped by its body, a reach term (see CarryShapingSettings). `cost` and
  // `scene` must outlive the plan.
  CarryPlan(Cost& cost, const Scene& scene, const mjData* start = nullptr,
            const CarryShapingSettings& settings = {}, bool shape = true);

  // Whether the program carries an object (and, with `shape`, its terms were added).
  bool active() const { return carry_.object >= 0; }
  const Carry& carry() const { return carry_; }

  // How the hand is oriented for the program: the target part's frame when it declares one (for
  // a carried object's part whose frame points down: top-down with the frame's yaw in the
  // body); for a carry of an object whose box fits between the open fingers, top-down across
  // its faces, or from the side when it goes through a low opening (Carry::from_side);
  // otherwise top-down with a free yaw. Given the state `d`, a carry across a box's
  // faces prefers the face yaw whose fingers close along the carry's horizontal direction, so
  // the hand's long side leads (see docs/motion.md). An open hand comes down on a box along
  // the fingers' width only within `grasp_distance_m` of its middle (as near as they close).
  HandMode grasp(const mjData* d = nullptr, double grasp_distance_m = kGraspDistance) const;

 private:
  void AddShaping(Cost& cost, const Scene& scene, const mjData* start);

  const Scene* scene_;
  const Cost* cost_;
  CarryShapingSettings shaping_;
  Carry carry_;
  int grasp_frame_site_ = -1;  // the palm's target part when it declares a grasp frame
};

}  // namespace replan
