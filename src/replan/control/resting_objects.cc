#include "replan/control/resting_objects.h"

#include <algorithm>
#include <cmath>

namespace replan {
namespace {

// The collision bit of this mechanism: moving geoms carry it in contype, frozen ones only in
// conaffinity, so a frozen object collides with moving bodies and nothing else.
constexpr int kFreezeBit = 1 << 30;

bool Collides(const mjModel* m, int g) { return m->geom_contype[g] || m->geom_conaffinity[g]; }

}  // namespace

RestingObjects::RestingObjects(const mjModel* m, RestingObjectSettings settings)
    : settings_(settings),
      object_of_body_(m->nbody, -1),
      radius_(m->nbody, 0.0),
      centre_(m->nbody, std::array<double, 3>{}) {
  std::vector<std::array<double, 6>> box(m->nbody, {1e9, 1e9, 1e9, -1e9, -1e9, -1e9});
  for (int g = 0; g < m->ngeom; ++g) {
    contype_.push_back(m->geom_contype[g]);
    conaffinity_.push_back(m->geom_conaffinity[g]);
    if ((m->geom_contype[g] | m->geom_conaffinity[g]) & kFreezeBit) return;  // bit in use
    if (!Collides(m, g)) continue;
    const int b = m->geom_bodyid[g];
    for (int i = 0; i < 3; ++i) {
      box[b][i] = std::min(box[b][i], m->geom_pos[3 * g + i] - m->geom_rbound[g]);
      box[b][3 + i] = std::max(box[b][3 + i], m->geom_pos[3 * g + i] + m->geom_rbound[g]);
    }
    radius_[b] = 1;  // has a collision geom; sized below
  }
  for (int b = 0; b < m->nbody; ++b) {
    if (radius_[b] == 0) continue;
    radius_[b] = 0;
    for (int i = 0; i < 3; ++i) centre_[b][i] = 0.5 * (box[b][i] + box[b][3 + i]);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != b || !Collides(m, g)) continue;
      radius_[b] = std::max(radius_[b], mju_dist3(m->geom_pos + 3 * g, centre_[b].data()) +
                                            m->geom_rbound[g]);
    }
  }
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_weldid[b] != 0 && radius_[b] > 0) moving_bodies_.push_back(b);
    const int j = m->body_jntadr[b];
    if (m->body_jntnum[b] < 1 || m->jnt_type[j] != mjJNT_FREE || object_of_body_[b] >= 0) continue;
    Object o;
    o.first_body = b;
    o.end_body = b + 1;
    // Bodies are numbered depth first: the subtree is the run of bodies whose parent is in it.
    while (o.end_body < m->nbody && m->body_parentid[o.end_body] >= b) ++o.end_body;
    o.qpos_adr = m->jnt_qposadr[j];
    o.dof_adr = m->jnt_dofadr[j];
    for (int c = o.first_body; c < o.end_body; ++c) {
      object_of_body_[c] = static_cast<int>(objects_.size());
      for (int k = 0; k < m->body_jntnum[c]; ++k) {
        const int jj = m->body_jntadr[c] + k;
        const int nq = m->jnt_type[jj] == mjJNT_FREE ? 7 : m->jnt_type[jj] == mjJNT_BALL ? 4 : 1;
        o.nq = m->jnt_qposadr[jj] + nq - o.qpos_adr;
      }
      if (m->body_dofnum[c] > 0) o.nv = m->body_dofadr[c] + m->body_dofnum[c] - o.dof_adr;
    }
    for (int g = 0; g < m->ngeom; ++g) {
      const int gb = m->geom_bodyid[g];
      if (gb >= o.first_body && gb < o.end_body && Collides(m, g)) o.geoms.push_back(g);
    }
    objects_.push_back(std::move(o));
  }
  available_ = !objects_.empty();
}

void RestingObjects::Prepare(mjModel* wm) const {
  for (int g = 0; g < wm->ngeom; ++g) {
    if (Collides(wm, g) && wm->body_weldid[wm->geom_bodyid[g]] != 0) {
      wm->geom_contype[g] = contype_[g] | kFreezeBit;
    }
  }
}

void RestingObjects::FindCentres(const mjData* d, Centres& out) const {
  out.resize(radius_.size());
  for (size_t b = 0; b < radius_.size(); ++b) {
    if (radius_[b] <= 0) continue;
    mju_rotVecMat(out[b].data(), centre_[b].data(), d->xmat + 9 * b);
    mju_addTo3(out[b].data(), d->xpos + 3 * b);
  }
}

bool RestingObjects::Near(int o, const Centres& centres, const std::vector<char>& frozen) const {
  const Object& obj = objects_[o];
  for (int b = obj.first_body; b < obj.end_body; ++b) {
    if (radius_[b] <= 0) continue;
    for (int a : moving_bodies_) {
      const int ao = object_of_body_[a];
      if (ao == o || (ao >= 0 && frozen[ao])) continue;
      const double gap =
          mju_dist3(centres[b].data(), centres[a].data()) - radius_[b] - radius_[a];
      if (gap < settings_.margin_m) return true;
    }
  }
  return false;
}

int RestingObjects::Select(const mjData* state, std::vector<char>& frozen) const {
  const int n = num_objects();
  frozen.assign(n, 0);
  if (!available_) return 0;
  for (int o = 0; o < n; ++o) {
    const Object& obj = objects_[o];
    bool rests = true;
    for (int i = 0; i < obj.nv && rests; ++i) {
      rests = std::abs(state->qvel[obj.dof_adr + i]) < settings_.rest_speed;
    }
    frozen[o] = rests;
  }
  // Thawing one object makes it a moving body the others are measured against.
  Centres centres;
  FindCentres(state, centres);
  for (bool changed = true; changed;) {
    changed = false;
    for (int o = 0; o < n; ++o) {
      if (frozen[o] && Near(o, centres, frozen)) {
        frozen[o] = 0;
        changed = true;
      }
    }
  }
  return static_cast<int>(std::count(frozen.begin(), frozen.end(), 1));
}

void RestingObjects::Apply(mjModel* wm, const std::vector<char>& frozen) const {
  for (int o = 0; o < num_objects(); ++o) {
    for (int g : objects_[o].geoms) {
      wm->geom_contype[g] = frozen[o] ? 0 : contype_[g] | kFreezeBit;
      wm->geom_conaffinity[g] = frozen[o] ? kFreezeBit : conaffinity_[g];
    }
  }
}

int RestingObjects::Hold(mjModel* wm, mjData* d, const mjData* start, std::vector<char>& frozen,
                         Centres& centres) const {
  int thawed = 0;
  if (std::find(frozen.begin(), frozen.end(), 1) == frozen.end()) return 0;
  FindCentres(d, centres);
  for (int o = 0; o < num_objects(); ++o) {
    if (!frozen[o]) continue;
    if (Near(o, centres, frozen)) {
      frozen[o] = 0;
      ++thawed;
      for (int g : objects_[o].geoms) {
        wm->geom_contype[g] = contype_[g] | kFreezeBit;
        wm->geom_conaffinity[g] = conaffinity_[g];
      }
      continue;
    }
    const Object& obj = objects_[o];
    mju_copy(d->qpos + obj.qpos_adr, start->qpos + obj.qpos_adr, obj.nq);
    mju_zero(d->qvel + obj.dof_adr, obj.nv);
  }
  return thawed;
}

}  // namespace replan
