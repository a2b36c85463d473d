#include "replan/sim/object_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace replan {
namespace {

// Axis-aligned box of one geom in its own frame: centre and half sizes. False for planes.
bool GeomLocalBox(const mjModel* m, int g, double centre[3], double half[3]) {
  const mjtNum* s = m->geom_size + 3 * g;
  centre[0] = centre[1] = centre[2] = 0;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      half[0] = half[1] = half[2] = s[0];
      return true;
    case mjGEOM_CAPSULE:
      half[0] = half[1] = s[0];
      half[2] = s[0] + s[1];
      return true;
    case mjGEOM_CYLINDER:
      half[0] = half[1] = s[0];
      half[2] = s[1];
      return true;
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      std::copy_n(s, 3, half);
      return true;
    case mjGEOM_HFIELD: {
      const mjtNum* h = m->hfield_size + 4 * m->geom_dataid[g];
      half[0] = h[0];
      half[1] = h[1];
      half[2] = 0.5 * (h[2] + h[3]);
      centre[2] = 0.5 * (h[2] - h[3]);
      return true;
    }
    case mjGEOM_MESH: {
      int mesh = m->geom_dataid[g];
      if (mesh < 0 || m->mesh_vertnum[mesh] == 0) return false;
      double lo[3], hi[3];
      std::fill_n(lo, 3, std::numeric_limits<double>::infinity());
      std::fill_n(hi, 3, -std::numeric_limits<double>::infinity());
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min<double>(lo[k], v[3 * i + k]);
          hi[k] = std::max<double>(hi[k], v[3 * i + k]);
        }
      }
      for (int k = 0; k < 3; ++k) {
        centre[k] = 0.5 * (lo[k] + hi[k]);
        half[k] = 0.5 * (hi[k] - lo[k]);
      }
      return true;
    }
    default:
      return false;
  }
}

}  // namespace

LocalBox BoundingBox(const mjModel* m, const mjData* d, int root, const std::vector<int>& bodies) {
  std::vector<bool> in_object(m->nbody, false);
  for (int b : bodies) in_object[b] = true;
  const mjtNum* rr = d->xmat + 9 * root;  // row-major, world = R * local
  const mjtNum* rp = d->xpos + 3 * root;
  double lo[3], hi[3];
  std::fill_n(lo, 3, std::numeric_limits<double>::infinity());
  std::fill_n(hi, 3, -std::numeric_limits<double>::infinity());
  bool any = false;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!in_object[m->geom_bodyid[g]]) continue;
    double c[3], h[3];
    if (!GeomLocalBox(m, g, c, h)) continue;
    const mjtNum* gr = d->geom_xmat + 9 * g;
    const mjtNum* gp = d->geom_xpos + 3 * g;
    // Geom pose in the root frame: R = Rroot^T Rgeom, p = Rroot^T (pgeom - proot).
    double rel[9], pos[3];
    for (int i = 0; i < 3; ++i) {
      pos[i] = 0;
      for (int k = 0; k < 3; ++k) pos[i] += rr[3 * k + i] * (gp[k] - rp[k]);
      for (int j = 0; j < 3; ++j) {
        rel[3 * i + j] = 0;
        for (int k = 0; k < 3; ++k) rel[3 * i + j] += rr[3 * k + i] * gr[3 * k + j];
      }
    }
    const mjtNum* size = m->geom_size + 3 * g;
    for (int i = 0; i < 3; ++i) {
      const double* row = rel + 3 * i;
      double centre = pos[i], half = 0;
      for (int j = 0; j < 3; ++j) centre += row[j] * c[j];
      // Round geoms have exact extents along any axis; the rest bound their local box.
      switch (m->geom_type[g]) {
        case mjGEOM_SPHERE:
          half = size[0];
          break;
        case mjGEOM_CAPSULE:
          half = std::abs(row[2]) * size[1] + size[0];
          break;
        case mjGEOM_CYLINDER:
          half = std::abs(row[2]) * size[1] +
                 size[0] * std::sqrt(std::max(0.0, 1.0 - row[2] * row[2]));
          break;
        case mjGEOM_ELLIPSOID:
          half = std::sqrt(std::pow(row[0] * size[0], 2) + std::pow(row[1] * size[1], 2) +
                           std::pow(row[2] * size[2], 2));
          break;
        default:
          for (int j = 0; j < 3; ++j) half += std::abs(row[j]) * h[j];
      }
      lo[i] = std::min(lo[i], centre - half);
      hi[i] = std::max(hi[i], centre + half);
    }
    any = true;
  }
  LocalBox out;
  if (any) {
    for (int i = 0; i < 3; ++i) {
      out.centre[i] = 0.5 * (lo[i] + hi[i]);
      out.half[i] = 0.5 * (hi[i] - lo[i]);
    }
  }
  return out;
}

std::array<double, 3> BoundingHalfExtents(const mjModel* m, const mjData* d, int root,
                                          const std::vector<int>& bodies) {
  return BoundingBox(m, d, root, bodies).half;
}

}  // namespace replan
