// The Executor over real physics: a task's World with its locks, the motion controller and the
// scene's cameras (colour, depth, object and part segmentation, perturbed variants).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "replan/agent/replan_loop.h"
#include "replan/bench/motion_world.h"
#include "replan/bench/task.h"
#include "replan/control/motion_controller.h"
#include "replan/sim/renderer.h"
#include "replan/sim/world.h"

namespace replan {

struct WorldExecutorSettings {
  MotionSettings motion;    // the MPC and its success / timeout rules
  int image_width = 1280;   // px, the nominal views' size (variants may be smaller)
  int image_height = 960;   // px
};

// The catalogue as the roles see it: `objects` (a Scene's, or a TaskInstance's with the seed's
// colours) with their parts, articulations (kind, closed and open values) and mobility.
std::vector<ObjectEntry> CatalogueEntries(const Scene& scene,
                                          const std::vector<SceneObject>& objects);

// Labels for parts segmentation: per body id, the full name of the articulation whose moving
// body it is or descends from (the innermost one when articulations nest), "" elsewhere.
std::vector<std::string> BodyPartNames(const Scene& scene);

class WorldExecutor : public Executor {
 public:
  // Builds the World of `task`, installs its locks and resets it for `seed`. The renderer is made
  // on the first image (headless EGL), so runs that never look need no OpenGL.
  WorldExecutor(const Task& task, uint64_t seed, WorldExecutorSettings settings = {});
  ~WorldExecutor() override;

  std::vector<ObjectEntry> Objects() const override;
  ProgramNames Names() const override;
  MotionResult Execute(const RewardProgram& program) override;
  // The scene camera's view at the settings' size; with request.geometry also metric depth and
  // object and part segmentation; request.variants extra scene-camera views, variant i (0, 1,
  // ...) drawn from the fixed seed 1000 + i: the camera moved by up to 1.5 cm per axis and
  // turned by up to 1 degree, the size scaled by 1, 0.75, 0.5, 1, ... (at least 160 x 120) and,
  // with geometry, Gaussian depth noise of 2, 4, 6, 2, ... mm; each view's CameraModel is the
  // pose it was rendered from. request.wrist appends the wrist camera's view (variant "");
  // request.motion_end the scene camera's view of the state at the last control step of the last
  // Execute before its retract (variant kMotionEndVariant), once a motion has run.
  Observation Observe(const ObservationRequest& request) override;

  // The task's own success predicate on the current state: the harness's ground truth, not
  // part of Executor and never shown to the agent.
  bool TaskSucceeded();

  // Called on every control step of Execute (progress display).
  void SetProgress(ProgressFn progress) { progress_ = std::move(progress); }
  // Called after every control step of Execute with the World (e.g. a video frame).
  void SetFrame(FrameFn frame) { frame_ = std::move(frame); }
  World& world() { return setup_.world(); }

 private:
  Renderer& renderer();
  // One view of `camera`, depth and segmentation when `geometry`, rendered from `scratch_`.
  CameraView Render(const std::string& name, const RenderCamera& camera, bool geometry);

  Task task_;
  WorldExecutorSettings settings_;
  MotionWorld setup_;  // the World, the task's instance and the motion controller
  std::unique_ptr<Renderer> renderer_;
  mjData* scratch_ = nullptr;          // the World's state with current kinematics, to render
  std::vector<std::string> part_names_;  // BodyPartNames of the scene
  ProgressFn progress_;
  FrameFn frame_;
  std::vector<double> motion_end_qpos_;  // qpos at the last motion's last step before the retract
};

}  // namespace replan
