#include "replan/bench/motion_world.h"

#include <utility>

namespace replan {

MotionWorld::MotionWorld(std::shared_ptr<const Scene> scene, const MotionSettings& settings)
    : scene_(std::move(scene)), world_(std::make_unique<World>(*scene_)) {
  controller_ = std::make_unique<MotionController>(*world_, settings);
}

MotionWorld::MotionWorld(const Task& task, uint64_t seed, const MotionSettings& settings)
    : scene_(task.scene), world_(std::make_unique<World>(*scene_)) {
  instance_ = std::make_unique<TaskInstance>(task, *world_);
  instance_->Reset(seed);
  controller_ = std::make_unique<MotionController>(*world_, settings);
}

}  // namespace replan
