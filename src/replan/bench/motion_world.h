// What motions run in: a World of a scene, or of a task with its locks installed and reset for a
// seed, and the motion controller that drives it. `replan motion`, the motion suite and the
// agent's executor each run their motions in one.
#pragma once

#include <cstdint>
#include <memory>

#include "replan/bench/task.h"
#include "replan/bench/task_instance.h"
#include "replan/control/motion_controller.h"
#include "replan/sim/scene.h"
#include "replan/sim/world.h"

namespace replan {

class MotionWorld {
 public:
  // The scene's World in its initial state.
  MotionWorld(std::shared_ptr<const Scene> scene, const MotionSettings& settings);
  // The task's World with its locks, reset to the task's initial state for `seed`.
  MotionWorld(const Task& task, uint64_t seed, const MotionSettings& settings);
  MotionWorld(const MotionWorld&) = delete;
  MotionWorld& operator=(const MotionWorld&) = delete;

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  MotionController& controller() { return *controller_; }
  // The task's instance (its locks, its predicate); null for a scene's World.
  TaskInstance* instance() { return instance_.get(); }
  const TaskInstance* instance() const { return instance_.get(); }
  const Scene& scene() const { return *scene_; }

 private:
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<World> world_;
  std::unique_ptr<TaskInstance> instance_;  // declared after world_: released before it
  std::unique_ptr<MotionController> controller_;
};

}  // namespace replan
