// `replan render`: one image of a scene from a named camera, as colour, depth or segmentation.
#include <fmt/format.h>

#include <memory>
#include <string>

#include "replan/bench/task.h"
#include "replan/bench/task_instance.h"
#include "replan/cli/commands.h"
#include "replan/common/error.h"
#include "replan/sim/image.h"
#include "replan/sim/renderer.h"
#include "replan/sim/scene.h"
#include "replan/sim/world.h"

namespace {

struct RenderOptions {
  std::string scene = "cabinet";
  std::string camera;  // empty: the scene's perceiver camera
  int width = 640;
  int height = 480;
  bool depth = false;
  bool segmentation = false;
  std::string output;
  std::string task;   // a task id or file: render its initial state (its scene, its colours)
  uint64_t seed = 0;  // the task's seed
};

// The scene's initial state: the arm at its home pose, positions computed.
mjData* InitialState(const replan::Scene& scene) {
  mjData* d = mj_makeData(scene.model());
  const replan::Robot& robot = scene.robot();
  for (int j = 0; j < replan::kArmDof; ++j) d->qpos[robot.qpos_adr[j]] = robot.home[j];
  mj_forward(scene.model(), d);
  return d;
}

int Run(const RenderOptions& opts) {
  std::shared_ptr<const replan::Scene> scene;
  std::unique_ptr<replan::World> world;  // with --task: the task's World at its initial state
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data(nullptr, &mj_deleteData);
  const mjModel* model = nullptr;
  if (!opts.task.empty()) {
    const replan::Task task = replan::LoadTask(opts.task);
    scene = task.scene;
    world = std::make_unique<replan::World>(*scene);
    replan::TaskInstance instance(task, *world);
    instance.Reset(opts.seed);
    model = world->model();  // the task's colours live in the World's model
    data.reset(mj_copyData(nullptr, model, world->data()));
    mj_forward(model, data.get());
  } else {
    scene = replan::Scene::Load(opts.scene);
    data.reset(InitialState(*scene));
    model = scene->model();
  }
  const std::string camera = opts.camera.empty() ? scene->scene_camera() : opts.camera;
  replan::Renderer renderer(model, opts.width, opts.height);
  std::string kind = "colour";
  if (opts.depth) {
    kind = "depth";
    replan::WritePng(opts.output, replan::DepthToGrey(renderer.RenderDepth(data.get(), camera)));
  } else if (opts.segmentation) {
    kind = "segmentation";
    replan::SegmentationImage seg =
        renderer.RenderSegmentation(data.get(), camera, scene->BodyObjectNames());
    replan::WritePng(opts.output, replan::SegmentationToColour(seg));
    const double total = static_cast<double>(seg.width) * seg.height;
    fmt::print("visible objects:\n");
    for (const auto& object : seg.Visible()) {
      fmt::print("  {:<24} {:>7} px  {:5.2f} %\n", object.name, object.pixels,
                 100.0 * object.pixels / total);
    }
  } else {
    replan::WritePng(opts.output, renderer.RenderRgb(data.get(), camera));
  }
  fmt::print("wrote {} ({} {}x{}, scene {}, camera {})\n", opts.output, kind, opts.width,
             opts.height, scene->name(), camera);
  return 0;
}

}  // namespace

REPLAN_COMMAND(Render) {
  auto opts = std::make_shared<RenderOptions>();
  auto* sub = app.add_subcommand("render", "Render one image of a scene from a named camera");
  sub->add_option("--scene", opts->scene, "scene package name or path")->capture_default_str();
  sub->add_option("--camera", opts->camera, "camera name (default: the scene's perceiver camera)");
  sub->add_option("--width", opts->width, "image width in pixels")->capture_default_str();
  sub->add_option("--height", opts->height, "image height in pixels")->capture_default_str();
  auto* depth = sub->add_flag("--depth", opts->depth, "write depth as grey (near is white)");
  auto* seg = sub->add_flag("--segmentation", opts->segmentation,
                            "write object segmentation as colours and list the visible objects");
  depth->excludes(seg);
  sub->add_option("-o,--output", opts->output, "PNG file to write")->required();
  auto* task = sub->add_option("--task", opts->task,
                               "task id (see `replan tasks`) or task file: render its initial state");
  sub->add_option("--seed", opts->seed, "the task's seed")->capture_default_str()->needs(task);
  return [opts]() -> int { return Run(*opts); };
}
