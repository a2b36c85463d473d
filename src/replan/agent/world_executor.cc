#include "replan/agent/world_executor.h"

#include "replan/control/cost.h"
#include "replan/sim/image.h"

#include <stdexcept>

namespace replan {

WorldExecutor::WorldExecutor(const Task& task, uint64_t seed, WorldExecutorSettings settings)
    : task_(task), settings_(std::move(settings)), controller_(settings_.motion) {
  world_ = std::make_unique<World>(*task_.scene);
  instance_ = std::make_unique<TaskInstance>(task_, *world_);
  instance_->Reset(seed);
}

WorldExecutor::~WorldExecutor() = default;

std::vector<ObjectEntry> WorldExecutor::Objects() const {
  std::vector<ObjectEntry> out;
  for (const SceneObject& o : instance_->Objects()) {
    ObjectEntry e{o.name, o.category, o.colour, o.description, {}, {}};
    for (const Part& p : o.parts) e.parts.push_back(p.name);
    for (const Articulation& a : o.articulations) e.joints.push_back(a.name);
    out.push_back(std::move(e));
  }
  return out;
}

ProgramNames WorldExecutor::Names() const { return NamesOf(*task_.scene); }

MotionResult WorldExecutor::Execute(const RewardProgram& program) {
  return controller_.Run(*world_, program, progress_);
}

Renderer& WorldExecutor::renderer() {
  if (!renderer_) {
    renderer_ = std::make_unique<Renderer>(world_->model(), settings_.image_width,
                                           settings_.image_height);
  }
  return *renderer_;
}

std::string WorldExecutor::RenderPng() {
  RgbImage image = renderer().RenderRgb(world_->data(), task_.scene->scene_camera());
  std::vector<uint8_t> png = EncodePng(image);
  return std::string(png.begin(), png.end());
}

bool WorldExecutor::TaskSucceeded() {
  Renderer* r = nullptr;
  try {
    r = &renderer();
  } catch (const std::runtime_error&) {
    // No headless OpenGL: predicates without visible() still work.
  }
  return instance_->Succeeded(r);
}

}  // namespace replan
