// The true simulation: physics, the arm's servo, hidden mechanisms, exact save and restore.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <string>
#include <vector>

#include "replan/sim/arm_controller.h"
#include "replan/sim/scene.h"

namespace replan {

// Everything that determines the future of a World: restoring it and stepping again reproduces
// the same trajectory bit for bit.
struct PhysicsState {
  double time = 0;
  std::vector<mjtNum> qpos, qvel, act, qacc_warmstart, ctrl, qfrc_applied, xfrc_applied;
  std::vector<mjtByte> eq_active;  // lives in mjModel in MuJoCo 2.2.2; locks may toggle it
  HandMode grasp;                  // the servo's orientation mode
};

class World {
 public:
  // A hook runs after every physics step (hidden mechanisms such as locks).
  using StepHook = std::function<void(World&)>;

  explicit World(const Scene& scene, ArmControllerSettings controller_settings = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scene& scene() const { return scene_; }
  const mjModel* model() const { return model_; }
  mjModel* mutable_model() { return model_; }  // the World's own copy; rollouts never see it
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }
  ArmController& controller() { return controller_; }
  const ArmController& controller() const { return controller_; }

  // Model defaults with the arm at its home pose, fingers open, at rest; clears statistics.
  void Reset();
  // One physics step under `action`; false once the simulation has diverged.
  bool Step(const Action& action);
  // `count` physics steps under the same action; false once diverged.
  bool Step(const Action& action, int count);

  void AddStepHook(StepHook hook) { hooks_.push_back(std::move(hook)); }
  // The action of the last Step (the servo's target), or the hold-still action after Reset;
  // not part of the saved state.
  const Action& last_action() const { return last_action_; }

  PhysicsState SaveState() const;
  void RestoreState(const PhysicsState& state);

  bool diverged() const { return !divergence_.empty(); }
  const std::string& divergence() const { return divergence_; }  // why, or "" if fine

  // How many of the two fingers touch the object (index into scene().objects()) right now.
  int FingersTouching(int object) const;
  // True when both fingers touch it.
  bool Holding(int object) const { return FingersTouching(object) == 2; }

  // Largest |qvel| / speed limit over the arm joints since the last ClearStatistics().
  double max_speed_ratio() const { return max_speed_ratio_; }
  // Catalogue objects the robot touched since the last ClearStatistics().
  std::vector<std::string> TouchedObjects() const;
  void ClearStatistics();

 private:
  void CheckDivergence();
  void RecordContacts();

  const Scene& scene_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  ArmController controller_;
  ArmControllerWorkspace workspace_;
  std::vector<StepHook> hooks_;
  std::string divergence_;
  double max_speed_ratio_ = 0;
  std::vector<char> touched_;  // per body
  Action last_action_{};
};

// Copies the fields of `src` that determine the future into `dst` (same model), for rollouts.
void CopyDynamicState(const mjModel* m, const mjData* src, mjData* dst);

}  // namespace replan
