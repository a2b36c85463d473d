#include "replan/bench/task_instance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "replan/common/error.h"
#include "replan/sim/frames.h"

namespace replan {
namespace {

constexpr int kPlacementDraws = 50;              // draws of the ranges before giving up
constexpr double kMaxStartPenetration_m = 0.01;  // deeper, an object starts inside another
                                                 // (a few mm settle out gently)
constexpr double kLockWidth = 1e-3;    // rad or m: width of the clamped range while locked
constexpr double kLockCatch = 0.03;    // rad or m: a joint this close to closed is locked
constexpr double kPlaceGap_m = 0.002;  // gap left under an object placed on another

// Uniform in [lo, hi] from 53 random bits: the same on every standard library.
double Uniform(std::mt19937_64& rng, const UniformRange& r) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return r.lo + (r.hi - r.lo) * u;
}

void YawQuat(double yaw, mjtNum q[4]) {
  q[0] = std::cos(0.5 * yaw);
  q[1] = q[2] = 0;
  q[3] = std::sin(0.5 * yaw);
}

// Placed relative to another object, after that object has moved.
bool Relative(const Placement& p) { return p.on >= 0 || p.at.has_value(); }

}  // namespace

// Lock state, shared with the World's step hook so the hook never outlives what it reads.
struct TaskInstance::Locks {
  struct Joint {
    const Articulation* articulation;
    std::vector<int> locks;  // indices into `task->locks` that hold this joint
    double range[2];         // the model's own range
    mjtByte limited;
    bool locked = false;
  };

  const Task* task = nullptr;
  bool enabled = true;
  mjData* scratch = nullptr;  // kinematics of the World's qpos, for position predicates
  std::vector<Joint> joints;
  std::vector<char> released;  // per lock: its predicate held at the last update
  const std::vector<std::string>* colours = nullptr;

  ~Locks() {
    if (scratch) mj_deleteData(scratch);
  }

  // Sets each joint's range from the World's current qpos.
  void Update(World& world) {
    if (!enabled || joints.empty()) return;
    const mjModel* m = world.model();
    PredicateContext ctx;
    ctx.m = m;
    ctx.d = world.data();
    ctx.colours = colours;
    bool kinematics = false;
    for (size_t i = 0; i < task->locks.size(); ++i) {
      const Predicate& p = task->locks[i].unlocked_while;
      if (p.needs_positions() && !kinematics) {
        mju_copy(scratch->qpos, world.data()->qpos, m->nq);
        mj_kinematics(m, scratch);
        kinematics = true;
      }
      ctx.d = p.needs_positions() ? scratch : world.data();
      released[i] = p.Evaluate(ctx);
    }
    mjModel* mm = world.mutable_model();
    for (Joint& j : joints) {
      bool hold = false;
      for (int l : j.locks) hold = hold || !released[l];
      const Articulation& a = *j.articulation;
      const double q = world.data()->qpos[a.qpos_adr];
      // Only a (nearly) closed joint locks, so the state is a function of qpos alone.
      hold = hold && std::abs(q - a.closed) <= kLockCatch;
      Set(mm, j, hold);
    }
  }

  static void Set(mjModel* m, Joint& j, bool hold) {
    const Articulation& a = *j.articulation;
    const int id = a.joint_id;
    if (hold) {
      const double far = a.closed + (a.open > a.closed ? kLockWidth : -kLockWidth);
      m->jnt_range[2 * id] = std::min(a.closed, far);
      m->jnt_range[2 * id + 1] = std::max(a.closed, far);
      m->jnt_limited[id] = 1;
    } else {
      m->jnt_range[2 * id] = j.range[0];
      m->jnt_range[2 * id + 1] = j.range[1];
      m->jnt_limited[id] = j.limited;
    }
    j.locked = hold;
  }

  void ReleaseAll(mjModel* m) {
    for (Joint& j : joints) Set(m, j, false);
  }
};

TaskInstance::TaskInstance(const Task& task, World& world)
    : task_(task), world_(world), locks_(std::make_shared<Locks>()) {
  const Scene& scene = *task_.scene;
  const mjModel* m = world_.model();
  if (world_.scene().name() != scene.name() || m->nq != scene.model()->nq ||
      m->nbody != scene.model()->nbody) {
    throw InputError(fmt::format("{}: task is for scene '{}', the World is of scene '{}'",
                                 task_.file, scene.name(), world_.scene().name()));
  }
  for (const SceneObject& obj : scene.objects()) colours_.push_back(obj.colour);
  for (size_t i = 0; i < scene.objects().size(); ++i) {
    boxes_.push_back(ObjectBoxOf(scene, static_cast<int>(i)));
  }
  Locks& locks = *locks_;
  locks.task = &task_;
  locks.colours = &colours_;
  locks.scratch = mj_makeData(m);
  locks.released.assign(task_.locks.size(), 1);
  for (size_t l = 0; l < task_.locks.size(); ++l) {
    for (const Articulation* a : task_.locks[l].joints) {
      auto it = std::find_if(locks.joints.begin(), locks.joints.end(),
                             [&](const Locks::Joint& j) { return j.articulation == a; });
      if (it == locks.joints.end()) {
        Locks::Joint j{a,
                       {},
                       {m->jnt_range[2 * a->joint_id], m->jnt_range[2 * a->joint_id + 1]},
                       m->jnt_limited[a->joint_id]};
        locks.joints.push_back(j);
        it = locks.joints.end() - 1;
      }
      it->locks.push_back(static_cast<int>(l));
    }
  }
  if (!locks.joints.empty()) {
    std::weak_ptr<Locks> weak = locks_;
    world_.AddStepHook([weak](World& w) {
      if (auto l = weak.lock()) l->Update(w);
    });
  }
}

TaskInstance::~TaskInstance() {
  locks_->enabled = false;
  locks_->ReleaseAll(world_.mutable_model());
}

void TaskInstance::Reset(uint64_t seed) {
  seed_ = seed;
  mjModel* m = world_.mutable_model();
  mjData* d = world_.data();
  locks_->ReleaseAll(m);
  world_.Reset();

  // Every random number of a draw is drawn first, in file order, so the draws never depend on
  // the state.
  std::mt19937_64 rng(seed);
  std::vector<size_t> colour_choice;
  for (const ColourChoice& c : task_.colours) colour_choice.push_back(rng() % c.colours.size());
  ApplyColours(colour_choice);
  // A draw that starts an object inside another is drawn again, from the same generator (so a
  // seed still gives one state): objects that start deep inside one another are thrown apart
  // as the scene settles, and the task is then not the one its file describes.
  const std::vector<mjtNum> start(d->qpos, d->qpos + m->nq);
  std::string overlap;
  for (int draw = 0; draw < kPlacementDraws; ++draw) {
    overlap = PlaceObjects(rng, start);
    if (overlap.empty()) break;
  }
  if (!overlap.empty()) {
    throw InputError(fmt::format(
        "{}: randomisation: seed {}: {} in each of {} draws of the declared ranges; move the "
        "object or narrow its ranges",
        task_.file, seed, overlap, kPlacementDraws));
  }
  SyncLocks();

  // Settle: objects come to rest under gravity while the arm holds its pose.
  const Action hold = world_.controller().CurrentAction(d);
  const int steps = static_cast<int>(std::lround(task_.settle_s / m->opt.timestep));
  world_.Step(hold, steps);
  d->time = 0;
  world_.ClearStatistics();
}

std::string TaskInstance::PlaceObjects(std::mt19937_64& rng, const std::vector<mjtNum>& start) {
  mjModel* m = world_.mutable_model();
  mjData* d = world_.data();
  const Scene& scene = *task_.scene;
  struct Offset {
    double dx, dy, yaw;
  };
  std::vector<Offset> offsets;
  for (const ObjectRandomisation& r : task_.randomised) {
    const double dx = Uniform(rng, r.dx_m), dy = Uniform(rng, r.dy_m);
    offsets.push_back({dx, dy, Uniform(rng, r.yaw_rad)});
  }
  std::copy(start.begin(), start.end(), d->qpos);
  for (const JointSetting& s : task_.joints) d->qpos[s.articulation->qpos_adr] = s.value;
  mj_kinematics(m, d);

  // Which placements apply is decided once, on the state before any object moves.
  std::vector<const Placement*> active;
  for (const Placement& p : task_.placements) {
    if (!p.when || p.when->Evaluate(PredicateContext{m, d, nullptr, &colours_}))
      active.push_back(&p);
  }
  auto placed_on = [&](int object) {
    return std::any_of(active.begin(), active.end(),
                       [&](const Placement* p) { return p->object == object && Relative(*p); });
  };
  for (const Placement* p : active) {
    if (Relative(*p)) continue;
    const int adr = scene.objects()[p->object].free_qpos_adr;
    if (p->pos_m) std::copy(p->pos_m->begin(), p->pos_m->end(), d->qpos + adr);
    if (p->yaw_rad) YawQuat(*p->yaw_rad, d->qpos + adr + 3);
  }
  auto add_offset = [&](size_t i) {
    const int adr = scene.objects()[task_.randomised[i].object].free_qpos_adr;
    d->qpos[adr] += offsets[i].dx;
    d->qpos[adr + 1] += offsets[i].dy;
    mjtNum turn[4], q[4];
    YawQuat(offsets[i].yaw, turn);
    mju_mulQuat(q, turn, d->qpos + adr + 3);
    mju_normalize4(q);
    mju_copy4(d->qpos + adr + 3, q);
  };
  for (size_t i = 0; i < task_.randomised.size(); ++i) {
    if (!placed_on(task_.randomised[i].object)) add_offset(i);
  }
  for (const Placement* p : active) {
    if (!Relative(*p)) continue;
    PlaceRelative(*p);
    for (size_t i = 0; i < task_.randomised.size(); ++i) {
      if (task_.randomised[i].object == p->object) add_offset(i);
    }
  }
  mj_forward(m, d);
  return Overlap();
}

std::string TaskInstance::Overlap() const {
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  const Scene& scene = *task_.scene;
  auto object_of = [&](int body) -> const SceneObject* {
    for (const SceneObject& o : scene.objects()) {
      if (std::find(o.body_ids.begin(), o.body_ids.end(), body) != o.body_ids.end()) return &o;
    }
    return nullptr;
  };
  auto name_of = [&](int body) {
    if (const SceneObject* o = object_of(body)) return o->name;
    const char* name = mj_id2name(m, mjOBJ_BODY, body);
    return std::string(name ? name : "an unnamed body");
  };
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > -kMaxStartPenetration_m) continue;
    int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    const SceneObject* o1 = object_of(b1);
    if (!o1 || !o1->movable) std::swap(b1, b2), o1 = object_of(b1);
    if (!o1 || !o1->movable) continue;  // the scene's own fixed parts are the scene's business
    return fmt::format("'{}' starts {:.1f} mm inside '{}'", o1->name, -c.dist * 1000, name_of(b2));
  }
  return "";
}

void TaskInstance::ApplyColours(const std::vector<size_t>& choice) {
  mjModel* m = world_.mutable_model();
  const Scene& scene = *task_.scene;
  for (size_t i = 0; i < task_.colours.size(); ++i) {
    const ColourChoice& c = task_.colours[i];
    const std::string& name = c.colours[choice[i]];
    const std::array<float, 4> rgba = TaskColourRgba(name);
    colours_[c.object] = name;
    if (c.material >= 0) {
      std::copy(rgba.begin(), rgba.end(), m->mat_rgba + 4 * c.material);
      continue;
    }
    const SceneObject& obj = scene.objects()[c.object];
    for (int g = 0; g < m->ngeom; ++g) {
      const bool mine = std::find(obj.body_ids.begin(), obj.body_ids.end(), m->geom_bodyid[g]) !=
                        obj.body_ids.end();
      // Geoms in group 3 and above are markers, not the object's look.
      if (mine && m->geom_group[g] < 3) std::copy(rgba.begin(), rgba.end(), m->geom_rgba + 4 * g);
    }
  }
}

void TaskInstance::PlaceRelative(const Placement& p) {
  const mjModel* m = world_.model();
  mjData* d = world_.data();
  const Scene& scene = *task_.scene;
  mj_kinematics(m, d);
  const SceneObject& a = scene.objects()[p.object];
  const ObjectBox& box_a = boxes_[p.object];
  const int support = p.on >= 0 ? p.on : p.at->object;
  const SceneObject& b = scene.objects()[support];
  const mjtNum* rb = d->xmat + 9 * b.body_id;
  std::array<double, 3> target{};
  if (p.on >= 0) {
    target = ObjectCentre(d, b, boxes_[support]);
    target[2] += ObjectHalfHeight(d, b, boxes_[support]);
  } else {
    target = scene.PointPosition(d, *p.at);
  }
  target[0] += rb[0] * p.offset_m[0] + rb[1] * p.offset_m[1];
  target[1] += rb[3] * p.offset_m[0] + rb[4] * p.offset_m[1];
  const int adr = a.free_qpos_adr;
  YawQuat(p.yaw_rad ? *p.yaw_rad : FloorYaw(d->xmat + 9 * b.body_id), d->qpos + adr + 3);
  mjtNum ra[9];
  mju_quat2Mat(ra, d->qpos + adr + 3);
  if (p.on >= 0) {  // resting on top: the object's bottom just above the support's top
    target[2] += std::abs(ra[6]) * box_a.half[0] + std::abs(ra[7]) * box_a.half[1] +
                 std::abs(ra[8]) * box_a.half[2] + kPlaceGap_m;
  }
  for (int i = 0; i < 3; ++i) {
    double offset = 0;
    for (int j = 0; j < 3; ++j) offset += ra[3 * i + j] * box_a.centre[j];
    d->qpos[adr + i] = target[i] - offset;
  }
  mj_kinematics(m, d);
}

bool TaskInstance::Succeeded(Renderer* renderer) const {
  return task_.success.Evaluate(world_, renderer, &colours_);
}

void TaskInstance::SyncLocks() { locks_->Update(world_); }

void TaskInstance::RestoreState(const PhysicsState& state) {
  world_.RestoreState(state);
  SyncLocks();
}

bool TaskInstance::locked(const std::string& articulation) const {
  for (const auto& j : locks_->joints) {
    if (j.articulation->name == articulation) return j.locked;
  }
  return false;
}

std::vector<SceneObject> TaskInstance::Objects() const {
  std::vector<SceneObject> objects = task_.scene->objects();
  for (size_t i = 0; i < objects.size(); ++i) objects[i].colour = colours_[i];
  return objects;
}

}  // namespace replan
