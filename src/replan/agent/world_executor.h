// The Executor over real physics: a task's World with its locks, the motion controller and the
// scene camera.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "replan/agent/replan_loop.h"
#include "replan/bench/task.h"
#include "replan/bench/task_instance.h"
#include "replan/control/motion_controller.h"
#include "replan/sim/renderer.h"
#include "replan/sim/world.h"

namespace replan {

struct WorldExecutorSettings {
  MotionSettings motion;    // the MPC and its success / timeout rules
  int image_width = 1280;   // px, the perceiver's image
  int image_height = 960;   // px
};

class WorldExecutor : public Executor {
 public:
  // Builds the World of `task`, installs its locks and resets it for `seed`. The renderer is made
  // on the first image (headless EGL), so runs that never look need no OpenGL.
  WorldExecutor(const Task& task, uint64_t seed, WorldExecutorSettings settings = {});
  ~WorldExecutor() override;

  std::vector<ObjectEntry> Objects() const override;
  ProgramNames Names() const override;
  MotionResult Execute(const RewardProgram& program) override;
  std::string RenderPng() override;
  bool TaskSucceeded() override;

  // Called on every control step of Execute (progress display).
  void SetProgress(ProgressFn progress) { progress_ = std::move(progress); }
  World& world() { return *world_; }

 private:
  Renderer& renderer();

  Task task_;
  WorldExecutorSettings settings_;
  std::unique_ptr<World> world_;
  std::unique_ptr<TaskInstance> instance_;
  std::unique_ptr<Renderer> renderer_;
  MotionController controller_;
  ProgressFn progress_;
};

}  // namespace replan
