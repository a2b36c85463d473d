#include "replan/reasoner/perception.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace replan::reasoner {

namespace {

constexpr size_t kMaxPoints = 3000;      // points kept per cloud
constexpr double kReferenceArea = 1280.0 * 960.0;
constexpr int kVisiblePixels = 50;       // at the reference area, as the task files' visible()

// The q-quantile of `v`, which it reorders.
double Percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  size_t k = static_cast<size_t>(std::clamp(q, 0.0, 1.0) * (v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Unit major axis of the points (power iteration on the covariance).
Vec3 MajorAxis(const std::vector<Vec3>& pts, const Vec3& c) {
  double m[3][3] = {};
  for (const auto& p : pts) {
    double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i][j] += d[i] * d[j];
    }
  }
  Vec3 v{1, 0.7, 0.3};
  for (int it = 0; it < 50; ++it) {
    Vec3 n{};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) n[i] += m[i][j] * v[j];
    }
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len < 1e-12) return {1, 0, 0};
    v = {n[0] / len, n[1] / len, n[2] / len};
  }
  return v;
}

// Unit major axis of the points' horizontal projection.
std::array<double, 2> MajorAxis2(const std::vector<Vec3>& pts) {
  double mx = 0, my = 0;
  for (const auto& p : pts) {
    mx += p[0];
    my += p[1];
  }
  mx /= std::max<size_t>(1, pts.size());
  my /= std::max<size_t>(1, pts.size());
  double sxx = 0, syy = 0, sxy = 0;
  for (const auto& p : pts) {
    sxx += (p[0] - mx) * (p[0] - mx);
    syy += (p[1] - my) * (p[1] - my);
    sxy += (p[0] - mx) * (p[1] - my);
  }
  double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return {std::cos(angle), std::sin(angle)};
}

void Finish(Cloud& c) {
  if (c.points.size() > kMaxPoints) {
    std::vector<Vec3> kept;
    const double step = static_cast<double>(c.points.size()) / kMaxPoints;
    for (double i = 0; i < c.points.size(); i += step) kept.push_back(c.points[static_cast<size_t>(i)]);
    c.points = std::move(kept);
  }
  if (c.points.empty()) return;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> v;
    double sum = 0;
    for (const auto& p : c.points) {
      v.push_back(p[k]);
      sum += p[k];
    }
    c.centroid[k] = sum / c.points.size();
    c.lo[k] = Percentile(v, 0.02);
    c.hi[k] = Percentile(v, 0.98);
  }
  Vec3 axis = MajorAxis(c.points, c.centroid);
  std::vector<double> proj;
  for (const auto& p : c.points) {
    proj.push_back((p[0] - c.centroid[0]) * axis[0] + (p[1] - c.centroid[1]) * axis[1] +
                   (p[2] - c.centroid[2]) * axis[2]);
  }
  c.extent_m = Percentile(proj, 0.98) - Percentile(proj, 0.02);
}

double Distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// Nearest distance between two clouds (each thinned to at most 600 points).
double NearestDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  const size_t sa = std::max<size_t>(1, a.size() / 600), sb = std::max<size_t>(1, b.size() / 600);
  double best = 1e9;
  for (size_t i = 0; i < a.size(); i += sa) {
    for (size_t j = 0; j < b.size(); j += sb) best = std::min(best, Distance(a[i], b[j]));
  }
  return best;
}

// The smallest-area rectangle holding the points' horizontal projection (1 % outliers dropped
// on each side), over rotations in 1 degree steps.
Footprint MinAreaRectangle(const std::vector<Vec3>& all) {
  std::vector<Vec3> pts;
  const size_t step = std::max<size_t>(1, all.size() / 1500);
  for (size_t i = 0; i < all.size(); i += step) pts.push_back(all[i]);
  Footprint best;
  double best_area = 1e18;
  for (int deg = 0; deg < 90; ++deg) {
    const double a = deg * M_PI / 180.0, ux = std::cos(a), uy = std::sin(a);
    std::vector<double> us, vs;
    for (const auto& p : pts) {
      us.push_back(p[0] * ux + p[1] * uy);
      vs.push_back(-p[0] * uy + p[1] * ux);
    }
    const double u0 = Percentile(us, 0.01), u1 = Percentile(us, 0.99);
    const double v0 = Percentile(vs, 0.01), v1 = Percentile(vs, 0.99);
    const double area = (u1 - u0) * (v1 - v0);
    if (area < best_area) {
      best_area = area;
      const double cu = 0.5 * (u0 + u1), cv = 0.5 * (v0 + v1);
      best = {cu * ux - cv * uy, cu * uy + cv * ux, ux, uy, 0.5 * (u1 - u0), 0.5 * (v1 - v0)};
    }
  }
  return best;
}

// The footprint's front: the outward edge normal that faces the robot's base (the world
// origin), since what the arm opens it opens from its own side; and the front face's offset
// from the centre along it.
std::pair<std::array<double, 2>, double> FrontOf(const Footprint& f) {
  const std::array<std::array<double, 3>, 4> normals = {{{f.ux, f.uy, f.half_u},
                                                          {-f.ux, -f.uy, f.half_u},
                                                          {-f.uy, f.ux, f.half_v},
                                                          {f.uy, -f.ux, f.half_v}}};
  const double len = std::max(1e-9, std::hypot(f.cx, f.cy));
  const double tx = -f.cx / len, ty = -f.cy / len;
  std::array<double, 3> best = normals[0];
  for (const auto& n : normals) {
    if (n[0] * tx + n[1] * ty > best[0] * tx + best[1] * ty) best = n;
  }
  return {{best[0], best[1]}, best[2]};
}

}  // namespace

bool Footprint::Contains(double x, double y, double margin_m) const {
  const double dx = x - cx, dy = y - cy;
  const double u = dx * ux + dy * uy, v = -dx * uy + dy * ux;
  return std::abs(u) <= half_u + margin_m && std::abs(v) <= half_v + margin_m;
}

ViewGeometry Measure(const CameraView& view) {
  ViewGeometry g;
  g.camera = view.camera;
  const DepthImage& depth = view.depth;
  const int w = depth.width, h = depth.height;
  g.pixel_scale = w * h / kReferenceArea;
  if (w == 0 || view.objects.width != w || view.objects.height != h) return g;
  const bool has_parts = view.parts.width == w && view.parts.height == h;
  // Every pixel counts; every `stride`-th in each direction becomes a point.
  const int stride = std::max(1, static_cast<int>(std::lround(std::sqrt(w * h / 200000.0))));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int label = view.objects.At(x, y);
      if (label < 0) continue;
      const std::string& name = view.objects.objects[label].name;
      if (name.empty()) continue;
      const int part_label = has_parts ? view.parts.At(x, y) : -1;
      const std::string* part =
          part_label >= 0 && !view.parts.objects[part_label].name.empty()
              ? &view.parts.objects[part_label].name
              : nullptr;
      Cloud& object = g.objects[name];
      Cloud& target = part ? g.parts[*part] : g.bodies[name];
      object.pixels++;
      target.pixels++;
      if (x % stride || y % stride) continue;
      const float d = depth.At(x, y);
      if (d <= 0 || d >= depth.far_m * 0.999f) continue;
      const Vec3 p = view.camera.BackProject(x, y, d);
      object.points.push_back(p);
      target.points.push_back(p);
    }
  }
  for (auto* clouds : {&g.objects, &g.bodies, &g.parts}) {
    for (auto& [name, cloud] : *clouds) Finish(cloud);
  }
  return g;
}

bool Perception::Visible(const ViewGeometry& g, const std::string& object) const {
  auto it = g.objects.find(object);
  const double threshold = std::max(5.0, kVisiblePixels * g.pixel_scale);
  return it != g.objects.end() && it->second.pixels >= threshold;
}

std::optional<Footprint> Perception::FootprintOf(const ViewGeometry& g,
                                                 const std::string& object) const {
  auto it = g.bodies.find(object);
  if (it == g.bodies.end() || it->second.points.size() < 30) return std::nullopt;
  return MinAreaRectangle(it->second.points);
}

ArticulationState Perception::State(const ViewGeometry& g, const ArticulationInfo& a) {
  auto it = g.parts.find(a.name);
  if (it == g.parts.end() || it->second.points.size() < 20) return {};
  const Cloud& part = it->second;
  const double travel = std::max(1e-6, a.travel());
  double fraction = 0;
  std::optional<Footprint> body;
  if (a.kind == "hinge" && catalogue_.Affords(a.object, "container")) body = FootprintOf(g, a.object);
  if (body) {
    // A door swings out of its container's front: the front is the side its part sticks out
    // of; the door's angle is that between its panel and the front.
    const auto normal = FrontOf(*body).first;
    const auto dir = MajorAxis2(part.points);
    const double along = std::abs(dir[0] * -normal[1] + dir[1] * normal[0]);
    fraction = std::acos(std::min(1.0, along)) / travel;
  } else {
    auto ref = first_seen_.find(a.name);
    const Vec3 axis = MajorAxis(part.points, part.centroid);
    if (ref == first_seen_.end()) {
      first_seen_[a.name] = {part.centroid, axis};
      fraction = 0;
    } else if (a.kind == "slide") {
      const Vec3& c0 = ref->second.centroid;
      fraction = std::hypot(part.centroid[0] - c0[0], part.centroid[1] - c0[1]) / travel;
    } else {
      const Vec3& a0 = ref->second.axis;
      const double dot = std::abs(a0[0] * axis[0] + a0[1] * axis[1] + a0[2] * axis[2]);
      fraction = std::acos(std::min(1.0, dot)) / travel;
    }
  }
  fraction = std::clamp(fraction, 0.0, 1.0);
  return {fraction < 0.15 ? "closed" : fraction >= 0.8 ? "open" : "ajar", fraction};
}

std::vector<Blocker> Perception::Blockers(const ViewGeometry& g, const ArticulationInfo& a) const {
  std::vector<Blocker> out;
  auto it = g.parts.find(a.name);
  if (it == g.parts.end() || it->second.points.empty()) return out;
  const Cloud& part = it->second;
  std::optional<Footprint> body = FootprintOf(g, a.object);
  std::array<double, 2> front{0, 0};
  double front_offset = 0;
  if (body) std::tie(front, front_offset) = FrontOf(*body);
  const auto dir = MajorAxis2(part.points);
  std::vector<double> along;
  for (const auto& p : part.points) along.push_back(p[0] * dir[0] + p[1] * dir[1]);
  const double width = Percentile(along, 0.98) - Percentile(along, 0.02);
  const double reach = std::max(0.06, 0.35 * width);
  for (const auto& [name, cloud] : g.objects) {
    if (name == a.object || !catalogue_.Is(name, "movable") || !Visible(g, name)) continue;
    if (cloud.hi[2] < part.lo[2] - 0.05 || cloud.lo[2] > part.hi[2] + 0.05) continue;
    if (body) {
      // In front of the face the part closes, not behind it (inside the container).
      const double ahead = front[0] * (cloud.centroid[0] - body->cx) +
                           front[1] * (cloud.centroid[1] - body->cy) - front_offset;
      if (ahead < -0.03) continue;
    }
    const double d = NearestDistance(cloud.points, part.points);
    if (d <= reach) out.push_back({name, d});
  }
  std::sort(out.begin(), out.end(),
            [](const Blocker& x, const Blocker& y) { return x.distance_m < y.distance_m; });
  return out;
}

std::optional<Perception::Pair> Perception::PairOf(const ViewGeometry& g, const std::string& object,
                                                   const std::string& other) const {
  auto x = g.objects.find(object);
  auto body = g.bodies.find(other);
  if (x == g.objects.end() || body == g.bodies.end() || x->second.points.empty()) return std::nullopt;
  std::optional<Footprint> f = FootprintOf(g, other);
  if (!f) return std::nullopt;
  return Pair{&x->second, &body->second, *f};
}

bool Perception::Inside(const ViewGeometry& g, const std::string& object,
                        const std::string& other) const {
  auto pair = PairOf(g, object, other);
  if (!pair) return false;
  // In: above the container's footprint, its bottom below the rim (it may stick out above low
  // walls) and not below the container's floor.
  const Vec3& p = pair->object->centroid;
  const double bottom = pair->object->lo[2];
  return pair->footprint.Contains(p[0], p[1], -0.005) && bottom < pair->other->hi[2] - 0.01 &&
         bottom >= pair->other->lo[2] - 0.02;
}

bool Perception::On(const ViewGeometry& g, const std::string& object,
                    const std::string& other) const {
  auto pair = PairOf(g, object, other);
  if (!pair) return false;
  // On: over the footprint, its bottom within 3 cm of the top.
  const Vec3& p = pair->object->centroid;
  const double gap = pair->object->lo[2] - pair->other->hi[2];
  return pair->footprint.Contains(p[0], p[1], 0.01) && gap > -0.03 && gap < 0.03;
}

std::vector<Atom> Perception::Facts(const ViewGeometry& g) {
  std::vector<Atom> facts;
  auto num = [](double v) { return fmt::format("{:.2f}", v); };
  for (const auto& o : catalogue_.objects()) {
    if (!Visible(g, o.name)) continue;
    facts.push_back({"visible", {o.name}});
    const Cloud& cloud = g.objects.at(o.name);
    facts.push_back({"range", {o.name, num(std::hypot(cloud.centroid[0], cloud.centroid[1]))}});
    facts.push_back({"extent", {o.name, num(cloud.extent_m)}});
    if (catalogue_.Affords(o.name, "actuator")) facts.push_back({"actuator", {o.name}});
    if (catalogue_.Affords(o.name, "pressure_sensor")) facts.push_back({"pressure_sensor", {o.name}});
  }
  for (const auto& o : catalogue_.objects()) {
    if (!o.movable || !Visible(g, o.name)) continue;
    for (const auto& c : catalogue_.objects()) {
      if (c.name == o.name) continue;
      if (catalogue_.Affords(c.name, "container") && Inside(g, o.name, c.name)) {
        facts.push_back({"inside", {o.name, c.name}});
      } else if ((catalogue_.Affords(c.name, "support") || catalogue_.Affords(c.name, "container")) &&
                 On(g, o.name, c.name)) {
        facts.push_back({"on", {o.name, c.name}});
      }
    }
  }
  for (const auto& a : catalogue_.articulations()) {
    ArticulationState s = State(g, a);
    if (!s.state.empty()) facts.push_back({s.state, {a.name}});
  }
  return facts;
}

}  // namespace replan::reasoner
