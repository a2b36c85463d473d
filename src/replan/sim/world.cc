#include "replan/sim/world.h"

#include <cmath>

#include "replan/common/error.h"
#include "replan/sim/contacts.h"

namespace replan {
namespace {

template <typename T>
void CopyInto(std::vector<T>& dst, const T* src, int n) {
  dst.assign(src, src + n);
}

}  // namespace

void CopyDynamicState(const mjModel* m, const mjData* src, mjData* dst) {
  dst->time = src->time;
  mju_copy(dst->qpos, src->qpos, m->nq);
  mju_copy(dst->qvel, src->qvel, m->nv);
  mju_copy(dst->act, src->act, m->na);
  mju_copy(dst->qacc_warmstart, src->qacc_warmstart, m->nv);
  mju_copy(dst->ctrl, src->ctrl, m->nu);
  mju_copy(dst->qfrc_applied, src->qfrc_applied, m->nv);
  mju_copy(dst->xfrc_applied, src->xfrc_applied, 6 * m->nbody);
}

World::World(const Scene& scene, ArmControllerSettings controller_settings)
    : scene_(scene),
      model_(mj_copyModel(nullptr, scene.model())),
      data_(mj_makeData(model_)),
      controller_(model_, scene.robot(), controller_settings),
      workspace_(model_) {
  if (!model_ || !data_) throw std::runtime_error("World: could not allocate the MuJoCo model/data");
  Reset();
}

World::~World() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void World::Reset() {
  mj_resetData(model_, data_);
  const Robot& robot = scene_.robot();
  for (int j = 0; j < kArmDof; ++j) data_->qpos[robot.qpos_adr[j]] = robot.home[j];
  for (int f = 0; f < 2; ++f) data_->qpos[robot.finger_qpos_adr[f]] = robot.finger_open_m;
  data_->ctrl[robot.gripper_actuator] = robot.finger_open_m;
  controller_.SetGrasp({});
  mj_forward(model_, data_);
  last_action_ = controller_.CurrentAction(data_);
  divergence_.clear();
  ClearStatistics();
}

bool World::Step(const Action& action) {
  if (diverged()) return false;
  last_action_ = action;
  mj_step1(model_, data_);
  controller_.Compute(model_, data_, action, workspace_);
  mj_step2(model_, data_);
  CheckDivergence();
  if (diverged()) return false;
  for (auto& hook : hooks_) hook(*this);
  RecordContacts();
  const Robot& robot = scene_.robot();
  for (int j = 0; j < kArmDof; ++j) {
    double ratio = std::abs(data_->qvel[robot.dof_adr[j]]) / robot.speed_max[j];
    if (ratio > max_speed_ratio_) max_speed_ratio_ = ratio;
  }
  return true;
}

bool World::Step(const Action& action, int count) {
  for (int i = 0; i < count; ++i) {
    if (!Step(action)) return false;
  }
  return true;
}

void World::CheckDivergence() {
  // MuJoCo resets the data itself on a bad acceleration; that is a teleport, so it ends the run.
  for (int w : {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS, mjWARN_BADCTRL}) {
    if (data_->warning[w].number > 0) {
      divergence_ = "MuJoCo warning " + std::to_string(w) + " at t=" + std::to_string(data_->time);
      return;
    }
  }
  for (int i = 0; i < model_->nv; ++i) {
    if (!std::isfinite(data_->qvel[i]) || std::abs(data_->qvel[i]) > 1e3) {
      divergence_ = "velocity of dof " + std::to_string(i) + " blew up at t=" +
                    std::to_string(data_->time);
      return;
    }
  }
}

void World::RecordContacts() {
  const Robot& robot = scene_.robot();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    int b1 = model_->geom_bodyid[c.geom1], b2 = model_->geom_bodyid[c.geom2];
    if (robot.OwnsBody(b1) && !robot.OwnsBody(b2)) touched_[b2] = 1;
    if (robot.OwnsBody(b2) && !robot.OwnsBody(b1)) touched_[b1] = 1;
  }
}

int World::FingersTouching(int object) const {
  int fingers = 0;
  for (int joint : scene_.robot().finger_joint) {
    for (const BodyContact& c : ContactsOf(model_, data_, model_->jnt_bodyid[joint])) {
      if (scene_.ObjectOfBody(model_->geom_bodyid[c.other_geom]) == object) {
        ++fingers;
        break;
      }
    }
  }
  return fingers;
}

std::vector<std::string> World::TouchedObjects() const {
  std::vector<std::string> out;
  std::vector<char> seen(scene_.objects().size(), 0);
  for (int b = 0; b < model_->nbody; ++b) {
    if (!touched_[b]) continue;
    int obj = scene_.ObjectOfBody(b);
    if (obj >= 0 && !seen[obj]) {
      seen[obj] = 1;
      out.push_back(scene_.objects()[obj].name);
    }
  }
  return out;
}

void World::ClearStatistics() {
  max_speed_ratio_ = 0;
  touched_.assign(model_->nbody, 0);
}

PhysicsState World::SaveState() const {
  PhysicsState s;
  s.time = data_->time;
  CopyInto(s.qpos, data_->qpos, model_->nq);
  CopyInto(s.qvel, data_->qvel, model_->nv);
  CopyInto(s.act, data_->act, model_->na);
  CopyInto(s.qacc_warmstart, data_->qacc_warmstart, model_->nv);
  CopyInto(s.ctrl, data_->ctrl, model_->nu);
  CopyInto(s.qfrc_applied, data_->qfrc_applied, model_->nv);
  CopyInto(s.xfrc_applied, data_->xfrc_applied, 6 * model_->nbody);
  CopyInto(s.eq_active, model_->eq_active, model_->neq);
  s.grasp = controller_.grasp();
  return s;
}

void World::RestoreState(const PhysicsState& s) {
  if (static_cast<int>(s.qpos.size()) != model_->nq || static_cast<int>(s.qvel.size()) != model_->nv) {
    throw std::invalid_argument("World::RestoreState: state was saved from another model");
  }
  mj_resetData(model_, data_);
  data_->time = s.time;
  mju_copy(data_->qpos, s.qpos.data(), model_->nq);
  mju_copy(data_->qvel, s.qvel.data(), model_->nv);
  mju_copy(data_->act, s.act.data(), model_->na);
  mju_copy(data_->qacc_warmstart, s.qacc_warmstart.data(), model_->nv);
  mju_copy(data_->ctrl, s.ctrl.data(), model_->nu);
  mju_copy(data_->qfrc_applied, s.qfrc_applied.data(), model_->nv);
  mju_copy(data_->xfrc_applied, s.xfrc_applied.data(), 6 * model_->nbody);
  for (int i = 0; i < model_->neq; ++i) model_->eq_active[i] = s.eq_active[i];
  controller_.SetGrasp(s.grasp);
  mj_forward(model_, data_);
  // mj_forward's solver overwrites the warm start; put the saved one back so the next step
  // matches the original trajectory exactly.
  mju_copy(data_->qacc_warmstart, s.qacc_warmstart.data(), model_->nv);
  divergence_.clear();
}

}  // namespace replan
