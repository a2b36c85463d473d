// The offline perceiver's eyes: what one rendered view with depth and instance segmentation
// shows, in the world frame. Every visible object's pixels are back-projected with the camera's
// intrinsics and pose into 3-D points; from those come boxes, sizes, relations (in, on, near,
// in front of) and the state of articulations (closed, ajar, open) from the geometry of their
// moving parts. Nothing here reads simulator state.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "replan/agent/observation.h"
#include "replan/reasoner/catalogue.h"
#include "replan/reasoner/facts.h"

namespace replan::reasoner {

using Vec3 = std::array<double, 3>;

// The points of one labelled thing in one view.
struct Cloud {
  int pixels = 0;                 // labelled pixels in the image
  std::vector<Vec3> points;       // world points of (a subsample of) those pixels
  Vec3 centroid{};
  Vec3 lo{}, hi{};                // robust (2 % / 98 %) world box
  double extent_m = 0;            // length along its longest axis (robust)
};

// An oriented rectangle in the horizontal plane: a footprint.
struct Footprint {
  double cx = 0, cy = 0;          // centre (m)
  double ux = 1, uy = 0;          // first axis (unit); the second is (-uy, ux)
  double half_u = 0, half_v = 0;  // half sizes along the axes (m)
  // Whether (x, y) lies inside the rectangle grown by `margin_m` (shrunk when negative).
  bool Contains(double x, double y, double margin_m = 0) const;
};

struct ViewGeometry {
  CameraModel camera;
  double pixel_scale = 1;               // the image's area relative to 1280 x 960
  std::map<std::string, Cloud> objects; // whole objects
  std::map<std::string, Cloud> bodies;  // objects without their moving parts (a cabinet's carcass)
  std::map<std::string, Cloud> parts;   // moving parts, by articulation name
};

// Measures one view (it must carry depth and segmentation).
ViewGeometry Measure(const CameraView& view);

// An articulation's state as seen.
struct ArticulationState {
  std::string state;     // "closed", "ajar" or "open"; "" when it cannot be seen
  double fraction = 0;   // estimated fraction of its travel
};

// A movable object near an articulation's moving part, in the way of its motion.
struct Blocker {
  std::string object;
  double distance_m = 0;  // nearest points' distance
};

class Perception {
 public:
  // `catalogue` must outlive it.
  explicit Perception(const Catalogue& catalogue) : catalogue_(catalogue) {}

  // Whether `object` shows at least the visibility threshold of pixels.
  bool Visible(const ViewGeometry& g, const std::string& object) const;
  // The state of `articulation`. A hinged door of a container is judged by its angle to the
  // container's front; other articulations by how far their part moved since this perceiver
  // first saw it (taken as their state then: closed).
  ArticulationState State(const ViewGeometry& g, const ArticulationInfo& articulation);
  // Movable objects in the way of `articulation`'s part, nearest first.
  std::vector<Blocker> Blockers(const ViewGeometry& g, const ArticulationInfo& articulation) const;
  // Whether `object`'s points lie in / on `other` (on: resting on its top).
  bool Inside(const ViewGeometry& g, const std::string& object, const std::string& other) const;
  bool On(const ViewGeometry& g, const std::string& object, const std::string& other) const;
  // Every fact the view shows: visible(x), inside/on relations, articulation states,
  // extent(x, metres) of every visible object and range(x, metres) from the robot's base.
  std::vector<Atom> Facts(const ViewGeometry& g);
  // The footprint of an object's body (without moving parts), when it has enough points.
  std::optional<Footprint> FootprintOf(const ViewGeometry& g, const std::string& object) const;

 private:
  // An object's cloud, another object's body cloud and that body's footprint.
  struct Pair {
    const Cloud* object;
    const Cloud* other;
    Footprint footprint;
  };
  std::optional<Pair> PairOf(const ViewGeometry& g, const std::string& object,
                             const std::string& other) const;

  struct Reference {
    Vec3 centroid{};
    Vec3 axis{};
  };
  const Catalogue& catalogue_;
  std::map<std::string, Reference> first_seen_;  // by articulation
};

}  // namespace replan::reasoner
