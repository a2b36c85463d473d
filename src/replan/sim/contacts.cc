#include "replan/sim/contacts.h"

namespace replan {

std::vector<BodyContact> ContactsOf(const mjModel* m, const mjData* d, int body) {
  std::vector<BodyContact> out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    if ((b1 == body) == (b2 == body)) continue;  // neither geom is the body's, or both are
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    BodyContact bc;
    bc.other_geom = b1 == body ? c.geom2 : c.geom1;
    bc.normal_force = f[0];
    // The normal (the frame's first row) points from geom1 to geom2.
    bc.normal_z = b2 == body ? c.frame[2] : -c.frame[2];
    out.push_back(bc);
  }
  return out;
}

}  // namespace replan
