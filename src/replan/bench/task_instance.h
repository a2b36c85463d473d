// A task applied to a World: the seeded initial state, the locks acting in the World, success.
//
// Locks are physical: while a lock holds, its joint's range in the World's own model is clamped
// to [closed, closed ± 1 mm or mrad], so the joint-limit constraint — a force, not a teleport —
// keeps the door shut. A step hook re-evaluates each lock after every physics step from the
// current qpos; a joint locks only while its predicate is false and it is near its closed value
// (a door that is open when the predicate turns false is caught when it next closes). The MPC's
// rollouts plan on the Scene's model, which never changes, so they do not see the locks.
//
// Save and restore: the lock state is a function of qpos alone, so after World::RestoreState call
// SyncLocks() (or use TaskInstance::RestoreState) and the future is the same bit for bit.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "replan/bench/task.h"
#include "replan/sim/world.h"

namespace replan {

class Renderer;

class TaskInstance {
 public:
  // Installs the task's locks on `world` (one step hook). `world` must be a World of the task's
  // scene and outlive this instance. Throws InputError when the scenes differ.
  TaskInstance(const Task& task, World& world);
  // Releases the locks (restores the joint ranges); the hook stays but does nothing.
  ~TaskInstance();
  TaskInstance(const TaskInstance&) = delete;
  TaskInstance& operator=(const TaskInstance&) = delete;

  // Resets the World to the task's initial state for `seed`: colours, joint values, placements,
  // random offsets, then settle_s of physics with the arm holding still; time restarts at 0.
  // The same seed gives the same state bit for bit.
  void Reset(uint64_t seed);

  // The success predicate on the World's current state (renderer: for visible()).
  bool Succeeded(Renderer* renderer = nullptr) const;

  // Re-derives every lock from the World's current qpos (after World::RestoreState).
  void SyncLocks();
  // World::RestoreState followed by SyncLocks.
  void RestoreState(const PhysicsState& state);
  // True while articulation `name` (full name) is held by a lock.
  bool locked(const std::string& articulation) const;

  const Task& task() const { return task_; }
  World& world() { return world_; }
  uint64_t seed() const { return seed_; }
  // Per object index: its colour as this seed reports it (catalogue colour unless randomised).
  const std::vector<std::string>& colours() const { return colours_; }
  // The scene's objects with this seed's colours, for object lists.
  std::vector<SceneObject> Objects() const;

 private:
  struct Locks;
  void ApplyColours(const std::vector<size_t>& choice);
  // Puts p.object on p.on's top or at p.at, in the support's current pose.
  void PlaceRelative(const Placement& p);
  // Draws the randomised offsets and places every object from the arm's start state `start`
  // (qpos); returns what starts inside what ("'a' starts 4.0 mm inside 'b'"), or "" when nothing
  // does.
  std::string PlaceObjects(std::mt19937_64& rng, const std::vector<mjtNum>& start);
  std::string Overlap() const;

  Task task_;
  World& world_;
  uint64_t seed_ = 0;
  std::vector<std::string> colours_;
  std::vector<ObjectBox> boxes_;  // per object
  std::shared_ptr<Locks> locks_;  // shared with the World's step hook
};

}  // namespace replan
