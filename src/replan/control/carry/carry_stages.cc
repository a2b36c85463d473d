#include "replan/control/carry/carry_stages.h"

#include <cmath>
#include <limits>

#include "replan/sim/frames.h"
#include "replan/sim/robot.h"

namespace replan {
namespace {

// The yaw a hand keeps once it holds the body it squared itself to. Following the body's faces
// instead, the hand turns with the body when it slips, and then turns further, until the long
// hand can jam across an opening. With a preferred yaw (the fingers closing along the way the
// object goes), the hand turns the held object to it: kept at the face it closed on, which can be
// up to 45 degrees off that way, the 20 cm hand can jam in the opening instead. Else it keeps
// the face it closed on. Modulo the hand's half turn, the one nearest the palm's yaw now.
double HeldYaw(const World& world, const HandMode& hand) {
  const mjData* d = world.data();
  if (!hand.has_preferred_yaw) return world.controller().TopDownYaw(d, 0);
  const double now = world.controller().CurrentAction(d)[3];
  return hand.preferred_yaw_rad + M_PI * std::round((now - hand.preferred_yaw_rad) / M_PI);
}

}  // namespace

CarryStages::CarryStages(Cost& cost, const Carry& carry, const Scene& scene,
                         const CarryStageSettings& settings, const HandMode& program_hand)
    : cost_(cost),
      carry_(carry),
      settings_(settings),
      active_(carry.object >= 0),
      hand_(program_hand),
      reach_body_(program_hand.descend_body),
      standoff_m_(program_hand.frame_standoff_m) {
  for (const auto& t : cost.terms()) base_weights_.push_back(t.weight);
  if (active_) {
    // Closing on a finger's touch is for an object grasped by its body from above; a part
    // approached along its frame from the side is touched long before the palm is at it, and
    // closing then shuts the hand short of the part.
    const CostTerm& palm = cost.terms()[carry_.palm_term];
    close_on_touch_ = palm.a.part == nullptr && palm.b.part == nullptr;
    // A box grasped by its body is gripped to its width less a squeeze, as a real gripper's
    // grasp(width, force) does: commanded shut, the light fingers' soft contacts let the full
    // grip force drive them deep into the box, which then squirts out sideways between the
    // pads.
    const SceneObject& o = scene.objects()[carry_.object];
    const int fits = FitsBetweenFingers(scene, o);
    double width = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 2; ++axis) {
      if (fits & (1 << axis)) width = std::min(width, 2 * o.half_extents[axis]);
    }
    const double open = 2 * scene.robot().finger_open_m;
    if (close_on_touch_ && std::isfinite(width)) {
      grip_ = std::max(0.0, (width - settings.grip_squeeze_m) / open);
    }
  }
}

double CarryStages::UpdateStage(const World& world) {
  if (!active_) return -1;
  const Carry& c = carry_;
  auto& terms = cost_.mutable_terms();
  const mjData* d = world.data();
  const CostTerm& palm = terms[c.palm_term];
  const mjtNum* palm_a = PointPosition(d, palm.a);
  const mjtNum* palm_b = PointPosition(d, palm.b);
  const double palm_distance = mju_dist3(palm_a, palm_b);
  const int touching = world.FingersTouching(c.object);
  const bool holding = touching == 2;
  holding_ = holding;
  terms[c.carry_term].weight = holding ? base_weights_[c.carry_term] : 0;
  if (c.clearance_term >= 0) terms[c.clearance_term].weight = holding ? 1.0 : 0;
  if (c.lift_term >= 0) terms[c.lift_term].weight = holding ? settings_.lift_weight : 0;
  if (c.support_term >= 0) terms[c.support_term].weight = holding ? 1.0 : 0;
  if (c.entry_term >= 0) terms[c.entry_term].weight = holding ? 1.0 : 0;
  if (c.entry_gate_term >= 0) {
    terms[c.entry_gate_term].weight = holding ? settings_.entry_gate_weight : 0;
  }
  if (c.reach_term >= 0) terms[c.reach_term].weight = holding ? 0 : 1.0;
  // Closing starts at the object, or as soon as a finger touches it with the palm near: an
  // open finger against a box shoves it along, and the palm's distance to its target then
  // stays where it is, so the planner has nothing to prefer and the box wanders. It goes on
  // while the palm stays near (the closing fingers nudge the object); the hand opens again
  // once it has clearly missed.
  // Only a finger beside it counts: one resting on its top, closed, pinches the top edges, and
  // an object lifted by its edges is lost.
  // And only a finger centred on the object's face: the fingers centre it along their closing
  // axis (the palm's y) as they close, but not across it; closed off the middle along the
  // palm's x, the pads catch the box's edge, turn it and hold it by a corner.
  const double near = 3 * settings_.grasp_distance_m;
  const mjtNum* palm_x = d->site_xmat + 9 * world.scene().robot().palm_site;  // first column
  // How far the palm is from the object along the approach: height for a hand pointing down,
  // depth along the palm's z for one held from the side.
  const double below =
      hand_.has_side_approach
          ? std::abs((palm_b[0] - palm_a[0]) * palm_x[2] + (palm_b[1] - palm_a[1]) * palm_x[5] +
                     (palm_b[2] - palm_a[2]) * palm_x[8])
          : std::abs(palm_a[2] - palm_b[2]);
  const double across = std::abs((palm_b[0] - palm_a[0]) * palm_x[0] +
                                 (palm_b[1] - palm_a[1]) * palm_x[3] +
                                 (palm_b[2] - palm_a[2]) * palm_x[6]);
  const bool beside = close_on_touch_ && touching > 0 &&
                      below < settings_.grasp_distance_m &&
                      across < settings_.grasp_distance_m;
  // And once the palm is over a box between walls and low enough that the pads reach
  // CarryShapingSettings::grip_depth_m down its faces (Carry::grip_height_m): between walls
  // the hand's body meets them before the palm is within grasp_distance_m of the box's
  // centre, and the open hand would stand over the box until it drifted into it.
  bool around = false;
  if (c.reach_term >= 0 && c.walled) {
    const CostTerm& reach = terms[c.reach_term];  // from the palm (a) to the box (b)
    const mjtNum *hand = PointPosition(d, reach.a), *box = PointPosition(d, reach.b);
    const AxesOffset off = HorizontalOffsetAlongAxes(palm_x, box[0] - hand[0], box[1] - hand[1]);
    around = off.y < reach.near_m && across < settings_.grasp_distance_m &&
             hand[2] - box[2] < c.grip_height_m;
  }
  if (holding || palm_distance < settings_.grasp_distance_m || around ||
      (beside && palm_distance < near)) {
    closing_ = true;
  } else if (palm_distance > near) {
    closing_ = false;
  }
  return closing_ ? grip_ : 1;
}

bool CarryStages::Update(const World& world) {
  HandMode next = hand_;
  next.gripper = UpdateStage(world);
  const bool reaching = !holding_ && !closing_;
  next.has_fixed_yaw = hand_.align_body >= 0 && holding_;
  if (next.has_fixed_yaw && !hand_.has_fixed_yaw) next.fixed_yaw_rad = HeldYaw(world, hand_);
  next.descend_body = reaching ? reach_body_ : -1;
  next.frame_standoff_m = reaching ? standoff_m_ : 0;
  if (next == hand_) return false;
  hand_ = next;
  return true;
}

}  // namespace replan
