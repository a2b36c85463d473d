// Whether the arm can hold each handle of a scene at the positions its articulation declares.
//
// A handle gripped in its own frame (`grasp: frame`) moves with its door or drawer; the arm can
// pull it open only while it can still hold the handle that way. A door hinged on the side away
// from the arm turns its handle away as it opens, and past some angle no posture holds it: a
// program asking for that angle cannot succeed whatever the planner does. The check tells a scene
// author where that happens, from the kinematics alone.
#pragma once

#include <string>
#include <vector>

#include "replan/sim/arm_controller.h"
#include "replan/sim/scene.h"

namespace replan {

struct HandleReachSample {
  double fraction = 0;     // 0 closed .. 1 open
  double joint_value = 0;  // rad or m
  FrameReach reach;
};

struct HandleReach {
  std::string part;          // the handle's full name, e.g. "wooden_cabinet_left_handle"
  std::string articulation;  // the articulation that moves it
  double closed = 0, open = 0;
  std::vector<HandleReachSample> samples;  // from closed to open, evenly spaced
  // The largest fraction up to which every sample from closed on is held; -1 when not even
  // the closed position is.
  double held_to_fraction = -1;
  bool held_throughout() const { return held_to_fraction >= 1; }
};

// For every frame-gripped part of every object that one of the object's articulations moves (the
// part's site hangs below the joint's body): the arm's reach over `samples` positions from
// closed to open (at least 2), every other joint of the scene at its model default, the arm
// from its home posture.
std::vector<HandleReach> CheckHandleReach(const Scene& scene, const ArmController& arm,
                                          int samples = 11);

// Whether the arm can put the palm at a part that declares its way in (`enter:`), the way a
// carried object goes in: from the side along a horizontal way in, or from above when it is
// entered from above. A cabinet's inside a real arm cannot reach that way asks for a place no
// program can make.
struct EntryReach {
  std::string part;          // the part's full name, e.g. "hinge_cabinet_inside"
  bool from_side = false;    // true: a horizontal way in, held from the side; false: from above
  double yaw_rad = 0;        // the way in's direction (from the side) or the hand's yaw (above)
  double pitch_rad = 0;      // from the side: the approach's tilt down
  FrameReach reach;
};

// For every part with a declared way in, the arm's reach to its site with every joint of the
// scene at its model default, held as a carry holds an object going there: from the side along
// a horizontal way in with less than `side_headroom_m` of room above the site, the approach
// tilted down by one of `side_pitches_rad` (the first reached, else the nearest miss; the
// carry's range, CarryShapingSettings); otherwise pointing down at the object's yaw.
std::vector<EntryReach> CheckEntryReach(const Scene& scene, const ArmController& arm,
                                        double side_headroom_m,
                                        const std::vector<double>& side_pitches_rad);

}  // namespace replan
