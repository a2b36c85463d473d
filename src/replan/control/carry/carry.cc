#include "replan/control/carry/carry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "replan/sim/arm_controller.h"
#include "replan/sim/contacts.h"
#include "replan/sim/frames.h"
#include "replan/sim/object_box.h"
#include "replan/sim/robot.h"

namespace replan {

std::vector<double> SidePitches(const CarryShapingSettings& s) {
  const int n = s.side_pitch_choices;
  if (s.side_pitch_max_rad <= s.side_pitch_rad || n < 2) return {s.side_pitch_rad};
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(s.side_pitch_rad + (s.side_pitch_max_rad - s.side_pitch_rad) * i / (n - 1));
  }
  return out;
}

int FitsBetweenFingers(const Scene& scene, const SceneObject& o) {
  const double opening = 2 * scene.robot().finger_open_m;
  const double margin = 0.01;
  return (2 * o.half_extents[0] + margin < opening ? 1 : 0) |
         (2 * o.half_extents[1] + margin < opening ? 2 : 0);
}

namespace {

bool IsPalm(const Scene& scene, const PointRef& r) {
  return r.kind == PointRef::Kind::kSite && r.id == scene.robot().palm_site;
}

// The hand's geometry (the tuned numbers are in CarryShapingSettings).
// How far the fingertips reach below the palm site (m).
constexpr double kFingertipBelowPalm = 0.015;
// A finger's thickness across its pad, from the pad's face to the finger's outside (m).
constexpr double kFingerThickness = 0.014;

// How far the open fingers' pads stand from a box's faces along their closing axis with the palm
// over its middle (m): the opening less the larger half size that fits between them.
double OpenFingerClearance(const Scene& scene, const SceneObject& o) {
  const int fits = FitsBetweenFingers(scene, o);
  const double half =
      std::max(fits & 1 ? o.half_extents[0] : 0.0, fits & 2 ? o.half_extents[1] : 0.0);
  return scene.robot().finger_open_m - half;
}

// The world height of the top of object `o`'s bounding box at the state `d`.
double TopHeight(const Scene& scene, const mjData* d, const SceneObject& o) {
  const LocalBox box = BoundingBox(scene.model(), d, o.body_id, o.body_ids);
  const mjtNum* rot = d->xmat + 9 * o.body_id;
  double top = d->xpos[3 * o.body_id + 2];
  for (int i = 0; i < 3; ++i) {
    top += rot[6 + i] * box.centre[i] + std::abs(rot[6 + i]) * box.half[i];
  }
  return top;
}

// How far the part `p` (a site) lies inside its object's bounding box along the part's way in:
// the distance from the site back along the way in to where it leaves the box (m); -1 when the
// way in is not horizontal. The box is the one the scene measured with every joint at its
// default, so a door's handle makes it deeper, which only moves the front out.
double FrontDistance(const Scene& scene, const mjData* d, const PointRef& p) {
  double ax, ay;
  if (p.object < 0 || !HorizontalEntry(d, p, &ax, &ay)) return -1;
  const SceneObject& o = scene.objects()[p.object];
  const mjtNum* origin = d->xpos + 3 * o.body_id;
  const mjtNum* rot = d->xmat + 9 * o.body_id;
  const mjtNum* site = d->site_xpos + 3 * p.id;
  const mjtNum world_rel[3] = {site[0] - origin[0], site[1] - origin[1], site[2] - origin[2]};
  const mjtNum world_way[3] = {ax, ay, 0};
  mjtNum rel[3], way[3];
  mju_mulMatTVec(rel, rot, world_rel, 3, 3);
  mju_mulMatTVec(way, rot, world_way, 3, 3);
  double out = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(way[i]) < 1e-6) continue;
    const double h = o.half_extents[i];
    out = std::min(out, (way[i] > 0 ? rel[i] + h : h - rel[i]) / std::abs(way[i]));
  }
  return std::isfinite(out) ? std::max(0.0, out) : -1;
}

// True when the term's second point is a part that declares the way it is entered.
bool TargetDeclaresEntry(const CostTerm& t) {
  return !t.b_fixed && t.b.part != nullptr && t.b.part->has_enter();
}

// The box geom the object stands on at `d`: the one its contacts push up on hardest, when it is
// a box with a vertical z axis, not the robot's and not part of object `except`; -1 if none.
int SupportBox(const Scene& scene, const mjData* d, const SceneObject& o, int except) {
  const mjModel* m = scene.model();
  int best = -1;
  double best_up = 0;
  for (const BodyContact& c : ContactsOf(m, d, o.body_id)) {
    const int body = m->geom_bodyid[c.other_geom];
    if (scene.robot().OwnsBody(body)) continue;
    if (except >= 0 && m->body_rootid[body] == m->body_rootid[scene.objects()[except].body_id]) {
      continue;
    }
    const double up = c.normal_force * c.normal_z;
    if (up > best_up) best_up = up, best = c.other_geom;
  }
  if (best < 0 || m->geom_type[best] != mjGEOM_BOX || d->geom_xmat[9 * best + 8] < 0.99) return -1;
  return best;
}

// The room (m) beside a box's faces across its body axis `axis` (0: x, 1: y): the lesser of the
// gaps from either face to the nearest geom that is neither the box's nor the robot's, along the
// axis at the box's centre and halfway down; infinity when nothing is there.
double SideRoom(const Scene& scene, const mjData* d, const SceneObject& o, int axis) {
  const mjModel* m = scene.model();
  const mjtNum* c = d->xpos + 3 * o.body_id;
  const mjtNum* rot = d->xmat + 9 * o.body_id;
  double room = std::numeric_limits<double>::infinity();
  for (double down : {0.0, 0.5 * o.half_extents[2]}) {
    const mjtNum from[3] = {c[0] - down * rot[2], c[1] - down * rot[5], c[2] - down * rot[8]};
    for (double side : {-1.0, 1.0}) {
      const mjtNum dir[3] = {side * rot[axis], side * rot[3 + axis], side * rot[6 + axis]};
      int geom = -1;
      const mjtNum distance = mj_ray(m, d, from, dir, kSceneGeomGroups, 1, o.body_id, &geom);
      if (distance >= 0) room = std::min(room, distance - o.half_extents[axis]);
    }
  }
  return room;
}

// How a posture of the arm sits in the scene: the least room any arm joint has to its nearer
// limit, as a fraction of its range, and whether the arm, so posed in `scratch` (a copy of the
// state), goes into a geom other than its own and `object`'s.
struct PostureFit {
  double room = 1;
  bool touches = false;
};

PostureFit FitOf(const Scene& scene, mjData* scratch, const std::vector<double>& joints,
                 const SceneObject& object) {
  const mjModel* m = scene.model();
  const Robot& robot = scene.robot();
  PostureFit fit;
  for (int j = 0; j < kArmDof; ++j) {
    scratch->qpos[robot.qpos_adr[j]] = joints[j];
    const double range = robot.q_max[j] - robot.q_min[j];
    fit.room = std::min(fit.room,
                        std::min(joints[j] - robot.q_min[j], robot.q_max[j] - joints[j]) / range);
  }
  mj_fwdPosition(m, scratch);
  for (int i = 0; i < scratch->ncon && !fit.touches; ++i) {
    const mjContact& c = scratch->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    const bool arm1 = robot.OwnsBody(b1), arm2 = robot.OwnsBody(b2);
    // The scene against itself or the arm against itself does not count.
    fit.touches = c.dist < 0 && arm1 != arm2 && (arm1 ? b2 : b1) != object.body_id;
  }
  return fit;
}

// The approach's tilt for an object held from the side along the horizontal direction `yaw_rad`
// and carried to `target` (see CarryShapingSettings::side_pitch_max_rad): of the pitches tried
// whose postures at the object's start and at the target (the palm at the object's centre) are
// both reached, the one whose least joint room over the two is largest, preferring those with
// the arm touching nothing else at either; side_pitch_rad when none is reached.
double SidePitch(const Scene& scene, const mjData* start, const SceneObject& object,
                 const mjtNum* target, double yaw_rad, const CarryShapingSettings& s) {
  const std::vector<double> pitches = SidePitches(s);
  if (pitches.size() < 2) return pitches.front();
  const mjModel* m = scene.model();
  const ArmController arm(m, scene.robot());
  const mjtNum* c = start->xpos + 3 * object.body_id;
  const std::array<std::array<double, 3>, 2> points = {
      std::array<double, 3>{c[0], c[1], c[2]},
      std::array<double, 3>{target[0], target[1], target[2]}};
  mjData* scratch = mj_copyData(nullptr, m, start);
  double best_pitch = s.side_pitch_rad;
  bool found = false;
  PostureFit best;
  for (double pitch : pitches) {
    PostureFit fit;
    bool reached = true;
    for (const auto& point : points) {
      const FrameReach reach = arm.SidePostureAt(m, start, point, yaw_rad, pitch);
      reached = reach.reached;
      if (!reached) break;
      const PostureFit at = FitOf(scene, scratch, reach.joints, object);
      fit.room = std::min(fit.room, at.room);
      fit.touches = fit.touches || at.touches;
    }
    if (!reached) continue;
    const bool better = !found || (best.touches && !fit.touches) ||
                        (best.touches == fit.touches && fit.room > best.room);
    if (better) best = fit, best_pitch = pitch, found = true;
  }
  mj_deleteData(scratch);
  return best_pitch;
}

}  // namespace

CarryPlan::CarryPlan(Cost& cost, const Scene& scene, const mjData* start,
                     const CarryShapingSettings& settings, bool shape)
    : scene_(&scene), cost_(&cost), shaping_(settings) {
  // The gripper takes the frame of the part the palm is sent to, when the part declares one.
  for (const CostTerm& t : cost.terms()) {
    if (t.kind != TermKind::kMinimizeDistance) continue;
    const PointRef* other = IsPalm(scene, t.a) ? &t.b : (IsPalm(scene, t.b) ? &t.a : nullptr);
    if (other && other->part && other->part->grasp_frame) {
      grasp_frame_site_ = other->id;
      break;
    }
  }
  if (shape) AddShaping(cost, scene, start);
}

void CarryPlan::AddShaping(Cost& cost, const Scene& scene, const mjData* start) {
  std::vector<CostTerm>& terms = cost.mutable_terms();
  const int program_terms = static_cast<int>(terms.size());
  for (int i = 0; i < program_terms && carry_.object < 0; ++i) {
    const CostTerm& t = terms[i];
    // A stack puts the object on another's top: a carry to a point as well.
    const bool moves = t.kind == TermKind::kMinimizeDistance ||
                       t.kind == TermKind::kMaximizeDistance || t.kind == TermKind::kStack;
    if (!moves || t.shaping != Shaping::kNone || t.b_fixed) continue;
    const bool a_movable = t.a.object >= 0 && scene.objects()[t.a.object].movable;
    if (!a_movable || IsPalm(scene, t.b) || t.a.object == t.b.object) continue;
    for (int j = 0; j < program_terms; ++j) {
      const CostTerm& p = terms[j];
      if (p.kind != TermKind::kMinimizeDistance || p.shaping != Shaping::kNone) continue;
      const PointRef* other = IsPalm(scene, p.a) ? &p.b : (IsPalm(scene, p.b) ? &p.a : nullptr);
      if (other && other->object == t.a.object) {
        carry_.object = t.a.object;
        carry_.palm_term = j;
        carry_.carry_term = i;
        break;
      }
    }
  }
  if (carry_.object < 0) return;
  const SceneObject& object = scene.objects()[carry_.object];
  const std::string& name = object.name;
  const CostTerm& palm = terms[carry_.palm_term];
  // Grasped by its body across faces that fit between the open fingers.
  const bool by_body = palm.a.part == nullptr && palm.b.part == nullptr &&
                       FitsBetweenFingers(scene, object) != 0;
  if (by_body && start != nullptr &&
      terms[carry_.carry_term].kind == TermKind::kMinimizeDistance) {
    // Through a low opening a hand pointing down cannot follow the object in: held from behind
    // along the way in instead.
    const CostTerm& t = terms[carry_.carry_term];
    double ex = 0, ey = 0;
    if (TargetDeclaresEntry(t) && HorizontalEntry(start, t.b, &ex, &ey)) {
      const mjtNum up[3] = {0, 0, 1};
      int geom = -1;
      const mjtNum room = mj_ray(scene.model(), start, PointPosition(start, t.b), up,
                                 kSceneGeomGroups, 1, object.body_id, &geom);
      if (room >= 0 && room < shaping_.side_headroom_m) {
        carry_.from_side = true;
        carry_.side_yaw_rad = std::atan2(ey, ex);
        carry_.side_pitch_rad = SidePitch(scene, start, object, PointPosition(start, t.b),
                                          carry_.side_yaw_rad, shaping_);
      }
    }
  }
  if (by_body && !carry_.from_side) {
    // Level with a box and beside it, the hand can stay there with a finger's outside against
    // its face: nearer costs a push, higher costs distance. Reached from above, the fingers come
    // down around it.
    CostTerm reach;
    reach.kind = TermKind::kMinimizeDistance;
    reach.shaping = Shaping::kReachFromAbove;
    reach.label = "reach from above (" + name + ")";
    reach.a = IsPalm(scene, palm.a) ? palm.a : palm.b;
    reach.b = IsPalm(scene, palm.a) ? palm.b : palm.a;
    // The fingertips reach kFingertipBelowPalm below the palm: they clear the top by
    // reach_clearance_m.
    reach.target = object.half_extents[2] + kFingertipBelowPalm + shaping_.reach_clearance_m;
    // Within reach_near_m..reach_far_m of it horizontally. But between walls the hand cannot
    // slide off a face a finger lands on: there, across the fingers' closing axis, it comes down
    // only as near as the open fingers clear the faces (the opening less the half size, 1 cm for
    // a 6 cm cube), and along their width within reach_along_near_m..reach_along_far_m. On open
    // ground that strict rule (with the servo's floor, see grasp) keeps open pads hovering
    // beside a box they never close on, so there the wider band holds in any direction.
    reach.near_m = shaping_.reach_near_m;
    reach.far_m = shaping_.reach_far_m;
    carry_.walled = start != nullptr &&
                    SideRoom(scene, start, object, 0) < shaping_.walled_room_m &&
                    SideRoom(scene, start, object, 1) < shaping_.walled_room_m;
    if (carry_.walled) {
      reach.palm_axes = true;
      reach.along_near_m = shaping_.reach_along_near_m;
      reach.along_far_m = shaping_.reach_along_far_m;
      reach.far_m = OpenFingerClearance(scene, object);
      reach.near_m = shaping_.descend_within_fraction * reach.far_m;
      carry_.grip_height_m = object.half_extents[2] + kFingertipBelowPalm - shaping_.grip_depth_m;
    }
    carry_.reach_term = cost.AddTerm(reach);
  }
  // A copy: AddTerm below grows the terms and would leave a reference dangling.
  const CostTerm t = terms[carry_.carry_term];
  // A shaping term on the same two points as the carry term.
  auto shaping = [&](Shaping kind, const std::string& what) {
    CostTerm s;
    s.kind = TermKind::kMinimizeDistance;
    s.shaping = kind;
    s.label = what + " (" + name + ")";
    s.a = t.a;
    s.b = t.b;
    return s;
  };
  if (t.kind == TermKind::kMaximizeDistance) {
    // Taken away: no target to stay above. Dragged along what it stands on, an object held
    // above its base turns about the grip (the friction at its base outweighs what the pads
    // hold); lifted, it hangs from the grip. It stays lifted for the whole carry: lifted only
    // near its start, it is set down on the way and dragged again.
    // Only for a grasp from above: a part held from the side may sit in a slot that does not let
    // it rise.
    if (start != nullptr && grasp(start).frame_site < 0) {
      CostTerm lift = shaping(Shaping::kCarryLift, "carry lift");
      lift.b_fixed = true;
      const mjtNum* p = PointPosition(start, t.a);
      lift.fixed_b = {p[0], p[1], p[2]};
      lift.target = shaping_.lift_m;
      carry_.lift_term = cost.AddTerm(lift);
      // A primary that only asks for distance is met as well with the object carried off what it
      // stood on and let go over the floor: it stays over that support's top.
      const int support = SupportBox(scene, start, object, t.b.object);
      if (support >= 0) {
        CostTerm over = shaping(Shaping::kCarryOverSupport, "carry over support");
        over.support_geom = support;
        // Its centre stays as far inside the top's edges as its own half-size, or as it began if
        // that was less: let go with its centre nearer an edge, an object can tip over it.
        const double half = std::max(object.half_extents[0], object.half_extents[1]);
        const double inset = -std::max(SupportOverhang(scene, start, over, 0),
                                       SupportOverhang(scene, start, over, 1));
        over.target = std::max(0.0, std::min(half, inset));
        carry_.support_term = cost.AddTerm(over);
      }
    }
    return;
  }
  CostTerm clearance = shaping(Shaping::kCarryClearance, "carry clearance");
  clearance.target = shaping_.clearance_m;
  clearance.near_m = shaping_.clearance_near_m;
  clearance.far_m = shaping_.clearance_far_m;
  if (t.kind == TermKind::kStack && t.b.object >= 0) {
    // Onto another object: its bottom clears the other's top by stack_clearance_m, and it comes
    // down only once over the other's top. Let down within the band of a point target, a cube
    // meets the side of the one it goes on, 4 cm off its centre, and knocks it over.
    const SceneObject& under = scene.objects()[t.b.object];
    clearance.target = t.stack_offset_m + shaping_.stack_clearance_m;
    clearance.far_m = std::min(under.half_extents[0], under.half_extents[1]);
    clearance.near_m = clearance.far_m / 3;
  }
  const bool entered = TargetDeclaresEntry(t);
  if (entered) {
    // Measured to the way in behind the target (see UnweightedTermCost): through the opening.
    clearance.near_m = shaping_.entry_through_m / 2;
    clearance.far_m = shaping_.entry_through_m;
    double ax, ay;
    if (start != nullptr && t.b.object >= 0 && shaping_.rim_clearance_m >= 0 &&
        !HorizontalEntry(start, t.b, &ax, &ay)) {
      // Entered from above: over the rim around the opening.
      const double rim = TopHeight(scene, start, scene.objects()[t.b.object]) -
                         PointPosition(start, t.b)[2];
      clearance.target = std::max(
          clearance.target, rim + object.half_extents[2] + shaping_.rim_clearance_m);
    }
  }
  carry_.clearance_term = cost.AddTerm(clearance);
  if (entered) {
    // Carried straight at the target from beside the opening, an object meets what stands next
    // to the opening (a wall, a closed door) and stays there; lined up with the opening first,
    // it goes straight in.
    CostTerm entry = shaping(Shaping::kCarryEntry, "carry entry");
    entry.near_m = shaping_.entry_through_m;
    carry_.entry_term = cost.AddTerm(entry);
    // carry_.from_side implies a start state.
    const double front = carry_.from_side && shaping_.entry_lined_up_m > 0
                             ? FrontDistance(scene, start, t.b)
                             : -1;
    if (front > 0) {
      CostTerm gate = shaping(Shaping::kCarryEntryGate, "carry entry gate");
      gate.target = front + std::max(object.half_extents[0], object.half_extents[1]) +
                    shaping_.entry_gate_margin_m;
      gate.near_m = shaping_.entry_lined_up_m;
      gate.far_m = 2 * shaping_.entry_lined_up_m;
      carry_.entry_gate_term = cost.AddTerm(gate);
    }
  }
}

HandMode CarryPlan::grasp(const mjData* d, double grasp_distance_m) const {
  const std::vector<CostTerm>& terms = cost_->terms();
  HandMode g;
  g.frame_site = grasp_frame_site_;
  if (carry_.object < 0 || scene_ == nullptr) return g;
  const SceneObject& o = scene_->objects()[carry_.object];
  if (g.frame_site >= 0) {
    // A carried object's top-down grasp frame (a handle on its top): the hand stays pointing
    // down with the frame's yaw in the body. Following the whole frame, the hand would tilt with
    // the object it holds, which tilts the object further.
    const mjModel* m = scene_->model();
    if (m->site_bodyid[g.frame_site] != o.body_id) return g;
    mjtNum mat[9];
    mju_quat2Mat(mat, m->site_quat + 4 * g.frame_site);
    const double approach_z = mat[8];  // the site's z axis (its third column) along body z
    if (approach_z > -0.9) {
      // Not a grasp from above: the open hand turns to the frame behind it. Turning on the way,
      // it reaches the part askew, the open fingers push it and close on it crooked.
      g.frame_standoff_m = shaping_.frame_standoff_m;
      return g;
    }
    g.frame_site = -1;
    g.align_body = o.body_id;
    // The fingers close along the site's y axis (the second column): its angle from body y.
    g.yaw_offset_rad = std::atan2(mat[4], mat[1]) - M_PI / 2;
    g.yaw_period_rad = M_PI;
    return g;
  }
  if (carry_.from_side) {
    // From behind along the way in; the open hand comes in along its approach axis only lined up
    // with the object, as it comes down onto a box from above (see the reach term).
    g.has_side_approach = true;
    g.side_yaw_rad = carry_.side_yaw_rad;
    g.side_pitch_rad = carry_.side_pitch_rad;
    const double half = std::max(o.half_extents[0], o.half_extents[1]);
    g.descend_body = o.body_id;
    g.descend_height_m = half + kFingertipBelowPalm + shaping_.reach_clearance_m;
    g.descend_above_m = half + kFingertipBelowPalm;
    g.descend_slope = shaping_.descend_slope;
    g.descend_within_y_m = shaping_.descend_within_fraction * OpenFingerClearance(*scene_, o);
    g.descend_within_x_m = grasp_distance_m;
    return g;
  }
  // The fingers close along the palm's y axis, which is the palm yaw minus a quarter turn.
  // Closing across the box's x extent needs yaw = body yaw + pi/2, across its y extent yaw =
  // body yaw (each modulo a half turn).
  const int fits = FitsBetweenFingers(*scene_, o);
  if (fits == 0) return g;
  const bool across_x = fits & 1, across_y = fits & 2;
  g.align_body = o.body_id;
  g.yaw_offset_rad = across_y ? 0 : M_PI / 2;
  g.yaw_period_rad = across_x && across_y ? M_PI / 2 : M_PI;
  if (d != nullptr && g.yaw_period_rad < M_PI) {
    // The hand is 20 cm long across the fingers' closing direction and 5 cm wide: with the
    // fingers closing along the way the object goes, its narrow side leads through an opening
    // (carried the other way round, the hand can jam across an opening and lose the object).
    // A target part that declares the way it is entered gives the direction; otherwise it is
    // the straight line from the object to the target, which for an object carried in from
    // beside the opening can be far off the way in.
    const CostTerm& t = terms[carry_.carry_term];
    double dx = 0, dy = 0;
    if (TargetDeclaresEntry(t)) {
      HorizontalEntry(d, t.b, &dx, &dy);  // leaves 0, 0 (no yaw) for a way in from above or below
    } else {
      const mjtNum* a = PointPosition(d, t.a);
      const mjtNum* b = t.b_fixed ? t.fixed_b.data() : PointPosition(d, t.b);
      dx = b[0] - a[0], dy = b[1] - a[1];
    }
    if (t.kind == TermKind::kMaximizeDistance) dx = -dx, dy = -dy;
    if (std::hypot(dx, dy) > 0.01) {
      g.has_preferred_yaw = true;
      g.preferred_yaw_rad = std::atan2(dy, dx) + M_PI / 2;  // the fingers close along palm y
    }
    // Unless the fingers have no room there: the open fingers' outsides stand the opening plus
    // kFingerThickness from the hand's middle (5.4 cm), so a box needs that less its half size
    // beside the faces they close on (2.4 cm for a 6 cm cube); with less, a finger comes down
    // on what stands beside the box and the fingers never shut.
    const double need = scene_->robot().finger_open_m + kFingerThickness;
    const double room_x = SideRoom(*scene_, d, o, 0), room_y = SideRoom(*scene_, d, o, 1);
    const double short_x = need - o.half_extents[0] - room_x;  // > 0: too little room
    const double short_y = need - o.half_extents[1] - room_y;
    if (std::max(short_x, short_y) > 0 &&
        std::abs(short_x - short_y) > shaping_.room_difference_m) {
      g.has_preferred_yaw = true;
      // Across x: the fingers close along body x, the palm's y; across y: along body y.
      g.preferred_yaw_rad = FloorYaw(d->xmat + 9 * o.body_id) + (short_x < short_y ? M_PI / 2 : 0);
    }
  }
  if (carry_.reach_term >= 0) {
    // The servo keeps the open hand up until it is over the box, square to it: a cost alone,
    // however weighted, lets the planner cut the corner, and a hand that comes down off the
    // middle along the closing axis, or still turning, lands a pad on the box's edge and tips
    // it.
    const CostTerm& reach = terms[carry_.reach_term];
    g.descend_body = o.body_id;
    g.descend_height_m = reach.target;
    g.descend_within_y_m = shaping_.descend_within_fraction * OpenFingerClearance(*scene_, o);
    g.descend_half_m = {o.half_extents[0], o.half_extents[1]};
    // On open ground only until the fingertips are down past its top: held up again whenever
    // the palm leaves that small window, the open pads beside a box rise and fall, never get low
    // enough to close, and a finger pushes the box over. Between walls the hand comes down only
    // over it.
    if (!carry_.walled) {
      g.descend_above_m = o.half_extents[2] + kFingertipBelowPalm;
      g.descend_slope = shaping_.descend_slope;
    }
    // Along the fingers' width only as far as the fingers still close (`grasp_distance_m`): let
    // down farther off that way, the open pads stand beside the box, never close, and drag it
    // when the floor lifts them again.
    g.descend_within_x_m = grasp_distance_m;
  }
  return g;
}

}  // namespace replan
