#include "replan/agent/world_executor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "replan/control/cost.h"
#include "replan/sim/image.h"

namespace replan {

namespace {

const char* JointKind(int type) {
  switch (type) {
    case mjJNT_HINGE: return "hinge";
    case mjJNT_SLIDE: return "slide";
    default: return "";
  }
}

CameraModel ModelOf(const std::string& name, const RenderCamera& camera) {
  CameraModel m;
  m.name = name;
  m.width = camera.width;
  m.height = camera.height;
  m.fovy_deg = camera.fovy_deg;
  m.pos = camera.pos;
  m.rot = camera.rot;
  return m;
}

// `camera` moved by up to `max_shift_m` per axis and turned about a random axis through its
// optical centre by up to `max_turn_deg`, drawn from `rng`.
RenderCamera Jitter(RenderCamera camera, std::mt19937_64& rng, double max_shift_m,
                    double max_turn_deg) {
  std::uniform_real_distribution<double> shift(-max_shift_m, max_shift_m);
  for (double& p : camera.pos) p += shift(rng);
  std::normal_distribution<double> normal(0.0, 1.0);
  double axis[3] = {normal(rng), normal(rng), normal(rng)};
  const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& a : axis) a = norm > 0 ? a / norm : 0;
  std::uniform_real_distribution<double> turn(-max_turn_deg, max_turn_deg);
  const double angle = turn(rng) * M_PI / 180.0;
  // Rodrigues: R = I + sin(a) K + (1 - cos(a)) K^2, applied in the world frame.
  const double s = std::sin(angle), c = 1 - std::cos(angle);
  const double k[9] = {0, -axis[2], axis[1], axis[2], 0, -axis[0], -axis[1], axis[0], 0};
  double r[9];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double kk = 0;
      for (int l = 0; l < 3; ++l) kk += k[3 * i + l] * k[3 * l + j];
      r[3 * i + j] = (i == j ? 1.0 : 0.0) + s * k[3 * i + j] + c * kk;
    }
  }
  std::array<double, 9> rotated{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int l = 0; l < 3; ++l) rotated[3 * i + j] += r[3 * i + l] * camera.rot[3 * l + j];
    }
  }
  camera.rot = rotated;
  return camera;
}

}  // namespace

std::vector<ObjectEntry> CatalogueEntries(const Scene& scene,
                                          const std::vector<SceneObject>& objects) {
  const mjModel* m = scene.model();
  std::vector<ObjectEntry> out;
  for (const SceneObject& o : objects) {
    ObjectEntry e;
    e.name = o.name;
    e.category = o.category;
    e.colour = o.colour;
    e.description = o.description;
    e.movable = o.movable;
    for (const Part& p : o.parts) e.parts.push_back(p.name);
    for (const Articulation& a : o.articulations) {
      e.joints.push_back(a.name);
      e.joint_kinds.push_back(a.joint_id >= 0 && a.joint_id < m->njnt
                                  ? JointKind(m->jnt_type[a.joint_id])
                                  : "");
      e.joint_closed.push_back(a.closed);
      e.joint_open.push_back(a.open);
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<std::string> BodyPartNames(const Scene& scene) {
  const mjModel* m = scene.model();
  std::vector<const Articulation*> articulations;
  for (const SceneObject& o : scene.objects()) {
    for (const Articulation& a : o.articulations) {
      if (a.joint_id >= 0 && a.joint_id < m->njnt) articulations.push_back(&a);
    }
  }
  // Parents have smaller body ids than their children: labelling outer articulations first lets
  // nested ones overwrite their own subtree.
  std::stable_sort(articulations.begin(), articulations.end(),
                   [m](const Articulation* a, const Articulation* b) {
                     return m->jnt_bodyid[a->joint_id] < m->jnt_bodyid[b->joint_id];
                   });
  std::vector<std::string> labels(m->nbody);
  for (const Articulation* a : articulations) {
    const int root = m->jnt_bodyid[a->joint_id];
    std::vector<char> inside(m->nbody, 0);
    inside[root] = 1;
    labels[root] = a->name;
    for (int b = root + 1; b < m->nbody; ++b) {
      if (inside[m->body_parentid[b]]) {
        inside[b] = 1;
        labels[b] = a->name;
      }
    }
  }
  return labels;
}

WorldExecutor::WorldExecutor(const Task& task, uint64_t seed, WorldExecutorSettings settings)
    : task_(task), settings_(std::move(settings)), setup_(task_, seed, settings_.motion) {}

WorldExecutor::~WorldExecutor() {
  if (scratch_) mj_deleteData(scratch_);
}

std::vector<ObjectEntry> WorldExecutor::Objects() const {
  return CatalogueEntries(*task_.scene, setup_.instance()->Objects());
}

ProgramNames WorldExecutor::Names() const { return NamesOf(*task_.scene); }

MotionResult WorldExecutor::Execute(const RewardProgram& program) {
  // Each control step calls the frame function and then reports its progress; the state of the
  // last step reported as not retracting is where the motion itself ended.
  const mjModel* m = setup_.world().model();
  std::vector<double> step_qpos(m->nq);
  motion_end_qpos_.clear();
  FrameFn frame = [&](const World& world) {
    std::copy(world.data()->qpos, world.data()->qpos + m->nq, step_qpos.begin());
    if (frame_) frame_(world);
  };
  ProgressFn progress = [&](const MotionProgress& p) {
    if (!p.retracting) motion_end_qpos_ = step_qpos;
    if (progress_) progress_(p);
  };
  return setup_.controller().Run(program, progress, frame);
}

Renderer& WorldExecutor::renderer() {
  if (!renderer_) {
    renderer_ = std::make_unique<Renderer>(setup_.world().model(), settings_.image_width,
                                           settings_.image_height);
  }
  return *renderer_;
}

CameraView WorldExecutor::Render(const std::string& name, const RenderCamera& camera,
                                 bool geometry) {
  Renderer& r = renderer();
  CameraView view;
  view.camera = ModelOf(name, camera);
  r.RenderRgbDepth(scratch_, camera, &view.rgb, geometry ? &view.depth : nullptr);
  view.camera.width = view.rgb.width;
  view.camera.height = view.rgb.height;
  if (geometry) {
    view.objects = r.RenderSegmentation(scratch_, camera, task_.scene->BodyObjectNames());
    view.parts = r.RenderSegmentation(scratch_, camera, part_names_);
  }
  return view;
}

Observation WorldExecutor::Observe(const ObservationRequest& request) {
  Renderer& r = renderer();
  // The World's state with every position-level quantity (bodies, cameras, tendons) computed
  // from its current qpos; the World itself is left untouched (its next step is bit for bit
  // the one it would have taken).
  const mjModel* m = setup_.world().model();
  scratch_ = mj_copyData(scratch_, m, setup_.world().data());
  mj_kinematics(m, scratch_);
  mj_comPos(m, scratch_);
  mj_camlight(m, scratch_);
  mj_tendon(m, scratch_);
  if (request.geometry && part_names_.empty()) part_names_ = BodyPartNames(*task_.scene);

  Observation observation;
  const std::string& scene_camera = task_.scene->scene_camera();
  const RenderCamera nominal = r.CameraOf(scratch_, scene_camera);
  observation.views.push_back(Render(scene_camera, nominal, request.geometry));

  constexpr double kScales[] = {1, 0.75, 0.5, 1, 0.75, 0.5};
  for (int i = 0; i < request.variants; ++i) {
    std::mt19937_64 rng(1000 + i);
    RenderCamera camera = Jitter(nominal, rng, 0.015, 1.0);
    const double scale = kScales[i % 6];
    camera.width = std::min(nominal.width,
                            std::max(160, static_cast<int>(std::lround(nominal.width * scale))));
    camera.height = std::min(nominal.height,
                             std::max(120, static_cast<int>(std::lround(nominal.height * scale))));
    CameraView view = Render(scene_camera, camera, request.geometry);
    const double sigma_mm = 2.0 * (1 + i % 3);
    view.variant = fmt::format("jitter {} ({:g}x", i, scale);
    if (request.geometry) {
      std::normal_distribution<float> noise(0.0f, static_cast<float>(sigma_mm / 1000.0));
      const float far = view.depth.far_m * (1 - 1e-3f);
      for (float& d : view.depth.depth_m) {
        if (d < far) d = std::max(1e-4f, d + noise(rng));
      }
      view.variant += fmt::format(", depth noise {:g} mm", sigma_mm);
    }
    view.variant += ")";
    observation.views.push_back(std::move(view));
  }

  if (request.wrist) {
    const std::string& wrist = task_.scene->wrist_camera();
    observation.views.push_back(Render(wrist, r.CameraOf(scratch_, wrist), request.geometry));
  }
  if (request.motion_end && static_cast<int>(motion_end_qpos_.size()) == m->nq) {
    std::copy(motion_end_qpos_.begin(), motion_end_qpos_.end(), scratch_->qpos);
    mj_kinematics(m, scratch_);
    mj_comPos(m, scratch_);
    mj_camlight(m, scratch_);
    mj_tendon(m, scratch_);
    CameraView view =
        Render(scene_camera, r.CameraOf(scratch_, scene_camera), request.geometry);
    view.variant = kMotionEndVariant;
    observation.views.push_back(std::move(view));
  }
  return observation;
}

bool WorldExecutor::TaskSucceeded() {
  Renderer* r = nullptr;
  try {
    r = &renderer();
  } catch (const std::runtime_error&) {
    // No headless OpenGL: predicates without visible() still work.
  }
  return setup_.instance()->Succeeded(r);
}

}  // namespace replan
