// Objects at rest, far from everything that moves, frozen in the planner's rollouts.
//
// A free object standing still out of reach of the arm (and of everything else that moves) does
// nothing within one planning horizon but rest on its support, and its resting contacts (four
// per box on a floor) are most of the constraint solver's work in a rollout. In a frozen
// object's rollouts its geoms collide only with moving bodies (not with the static world or
// other frozen objects), and after every physics step its pose is put back where the rollout
// began. It thaws in a rollout as soon as a moving body's bounding sphere comes within a margin
// of its own; from then on it moves by physics, from where it rested.
//
// This works on a planning model only: each rollout worker needs its own copy of the model,
// whose collision masks it changes. The World's model is never touched.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace replan {

struct RestingObjectSettings {
  double rest_speed = 0.02;  // m/s or rad/s: an object whose every velocity is under this rests
  double margin_m = 0.05;    // m: it thaws once a moving body's bounding sphere is this near
};

class RestingObjects {
 public:
  // Finds the free objects (bodies with a free joint, their subtrees included) and every body's
  // bounding sphere in `model`. Freezing is unavailable (Available() false) when the model has
  // no free object or already uses the collision bit this needs.
  RestingObjects(const mjModel* model, RestingObjectSettings settings);

  bool Available() const { return available_; }
  int num_objects() const { return static_cast<int>(objects_.size()); }

  // Gives a worker's copy of the model the collision bit every moving collision geom carries.
  void Prepare(mjModel* worker_model) const;

  // The objects to freeze in rollouts starting from `state`: at rest and, iterated until no more
  // change, far from every moving body that is not frozen. `frozen` gets one flag per object.
  // Needs `state`'s kinematics (xpos).
  int Select(const mjData* state, std::vector<char>& frozen) const;

  // Sets a worker model's collision masks for the flagged objects (frozen) and the others.
  void Apply(mjModel* worker_model, const std::vector<char>& frozen) const;

  // Room for the bodies' sphere centres, one per worker, so the rollouts do not allocate.
  using Centres = std::vector<std::array<double, 3>>;

  // After a physics step of a rollout from `start`: thaws every frozen object a moving body has
  // come near (kinematics of `d` needed) and puts the others back at their start pose, at rest.
  // Returns how many thawed.
  int Hold(mjModel* worker_model, mjData* d, const mjData* start, std::vector<char>& frozen,
           Centres& scratch) const;

 private:
  struct Object {
    int first_body = 0, end_body = 0;  // its subtree: bodies first_body .. end_body - 1
    int qpos_adr = 0, nq = 0;          // its joints' positions, contiguous
    int dof_adr = 0, nv = 0;           // and velocities
    std::vector<int> geoms;            // its collision geoms
  };
  // Whether a body of object `o` is within the margin of a moving body outside every frozen
  // object, in `d`'s kinematics.
  bool Near(int o, const Centres& centres, const std::vector<char>& frozen) const;

  RestingObjectSettings settings_;
  bool available_ = false;
  std::vector<Object> objects_;
  std::vector<int> object_of_body_;   // object index per body, -1 for the rest
  // Per body: a sphere holding its collision geoms, its centre in the body's frame (the middle
  // of the geoms' bounding box); radius 0 when it has none.
  std::vector<double> radius_;
  std::vector<std::array<double, 3>> centre_;
  // The spheres' world centres in `d`.
  void FindCentres(const mjData* d, Centres& out) const;
  std::vector<int> moving_bodies_;    // bodies that move (not welded to the world) with a sphere
  std::vector<int> contype_, conaffinity_;  // the model's own masks
};

}  // namespace replan
