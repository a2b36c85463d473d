// Evaluation of parsed predicates, and the object boxes that on() and inside() measure.
#include "replan/bench/predicate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "replan/bench/predicate_node.h"
#include "replan/sim/image.h"
#include "replan/sim/object_box.h"
#include "replan/sim/renderer.h"
#include "replan/sim/world.h"

namespace replan {
namespace {

using Node = Predicate::Node;

// `v` (world) expressed in the frame of body `body`.
std::array<double, 3> ToBodyFrame(const mjData* d, int body, const double v[3]) {
  const mjtNum* r = d->xmat + 9 * body;
  const mjtNum* p = d->xpos + 3 * body;
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) out[i] += r[3 * k + i] * (v[k] - p[k]);
  }
  return out;
}

bool Compare(double x, Node::Op op, double v) {
  switch (op) {
    case Node::Op::kLess:
      return x < v;
    case Node::Op::kLessEqual:
      return x <= v;
    case Node::Op::kGreater:
      return x > v;
    default:
      return x >= v;
  }
}

class Evaluator {
 public:
  Evaluator(const Scene* scene, const PredicateContext& ctx) : scene_(scene), ctx_(ctx) {}

  bool Eval(const Node& n) {
    switch (n.kind) {
      case Node::Kind::kTrue:
        return true;
      case Node::Kind::kFalse:
        return false;
      case Node::Kind::kAnd:
        for (const auto& operand : n.operands) {
          if (!Eval(*operand)) return false;
        }
        return true;
      case Node::Kind::kOr:
        for (const auto& operand : n.operands) {
          if (Eval(*operand)) return true;
        }
        return false;
      case Node::Kind::kNot:
        return !Eval(*n.operands[0]);
      case Node::Kind::kCompare:
        return Compare(Quantity(n), n.op, n.value);
      case Node::Kind::kOn:
        return On(n);
      case Node::Kind::kInside:
        return Inside(n);
      case Node::Kind::kVisible:
        return Visible(n);
      case Node::Kind::kSameColour:
        return Colour(n.object_a) == Colour(n.object_b);
    }
    return false;
  }

 private:
  double Quantity(const Node& n) const {
    if (n.quantity == Node::Quantity::kDistance) {
      auto a = scene_->PointPosition(ctx_.d, n.point_a);
      auto b = scene_->PointPosition(ctx_.d, n.point_b);
      return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    }
    const double q = ctx_.d->qpos[n.articulation->qpos_adr];
    if (n.quantity == Node::Quantity::kJoint) return q;
    return (q - n.articulation->closed) / (n.articulation->open - n.articulation->closed);
  }

  const SceneObject& Object(int i) const { return scene_->objects()[i]; }

  bool On(const Node& n) const {
    const SceneObject& a = Object(n.object_a);
    const SceneObject& b = Object(n.object_b);
    const auto ca = ObjectCentre(ctx_.d, a, n.box_a);
    const auto cb = ObjectCentre(ctx_.d, b, n.box_b);
    const double bottom_a = ca[2] - ObjectHalfHeight(ctx_.d, a, n.box_a);
    const double top_b = cb[2] + ObjectHalfHeight(ctx_.d, b, n.box_b);
    if (std::abs(bottom_a - top_b) > n.settings.on_gap_m) return false;
    // a's centre over b's footprint, in b's frame.
    const auto local = ToBodyFrame(ctx_.d, b.body_id, ca.data());
    for (int i = 0; i < 2; ++i) {
      if (std::abs(local[i] - n.box_b.centre[i]) > n.box_b.half[i]) return false;
    }
    return true;
  }

  bool Inside(const Node& n) const {
    const SceneObject& a = Object(n.object_a);
    const SceneObject& b = Object(n.object_b);
    const auto ca = ObjectCentre(ctx_.d, a, n.box_a);
    if (n.inside_site >= 0) {
      const mjtNum* s = ctx_.d->site_xpos + 3 * n.inside_site;
      return std::hypot(ca[0] - s[0], ca[1] - s[1], ca[2] - s[2]) <= n.settings.inside_part_m;
    }
    const auto local = ToBodyFrame(ctx_.d, b.body_id, ca.data());
    for (int i = 0; i < 3; ++i) {
      if (std::abs(local[i] - n.box_b.centre[i]) > n.box_b.half[i]) return false;
    }
    return true;
  }

  bool Visible(const Node& n) {
    if (!ctx_.renderer) {
      throw std::logic_error("visible(" + Object(n.object_a).name +
                             ") needs a renderer, and none was given to Predicate::Evaluate");
    }
    if (!segmentation_) {
      segmentation_ = std::make_unique<SegmentationImage>(ctx_.renderer->RenderSegmentation(
          ctx_.d, scene_->scene_camera(), scene_->BodyObjectNames()));
    }
    for (const auto& obj : segmentation_->objects) {
      if (obj.name == Object(n.object_a).name) return obj.pixels >= n.min_pixels;
    }
    return false;
  }

  const std::string& Colour(int object) const {
    if (ctx_.colours && object < static_cast<int>(ctx_.colours->size())) {
      return (*ctx_.colours)[object];
    }
    return Object(object).colour;
  }

  const Scene* scene_;  // null only for the constant predicates
  const PredicateContext& ctx_;
  std::unique_ptr<SegmentationImage> segmentation_;  // rendered once per evaluation
};

// Recursion is bounded: the parser limits nesting to kMaxPredicateDepth.
bool UsesKind(const Node* n, bool (*test)(const Node&)) {
  if (!n) return false;
  if (test(*n)) return true;
  for (const auto& operand : n->operands) {
    if (UsesKind(operand.get(), test)) return true;
  }
  return false;
}

}  // namespace

ObjectBox ObjectBoxOf(const Scene& scene, int object) {
  const mjModel* m = scene.model();
  const SceneObject& obj = scene.objects()[object];
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const LocalBox local = BoundingBox(m, d, obj.body_id, obj.body_ids);
  mj_deleteData(d);
  ObjectBox box;
  box.centre = local.centre;
  box.half = obj.half_extents;
  return box;
}

std::array<double, 3> ObjectCentre(const mjData* d, const SceneObject& obj, const ObjectBox& box) {
  const mjtNum* r = d->xmat + 9 * obj.body_id;
  const mjtNum* p = d->xpos + 3 * obj.body_id;
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) {
    out[i] = p[i];
    for (int j = 0; j < 3; ++j) out[i] += r[3 * i + j] * box.centre[j];
  }
  return out;
}

double ObjectHalfHeight(const mjData* d, const SceneObject& obj, const ObjectBox& box) {
  const mjtNum* r = d->xmat + 9 * obj.body_id;
  return std::abs(r[6]) * box.half[0] + std::abs(r[7]) * box.half[1] + std::abs(r[8]) * box.half[2];
}

bool Predicate::Evaluate(const PredicateContext& ctx) const {
  return Evaluator(scene_, ctx).Eval(*root_);
}

bool Predicate::Evaluate(const World& world, Renderer* renderer,
                         const std::vector<std::string>* colours) const {
  PredicateContext ctx;
  ctx.m = world.model();
  ctx.d = world.data();
  ctx.renderer = renderer;
  ctx.colours = colours;
  return Evaluate(ctx);
}

bool Predicate::needs_renderer() const {
  return UsesKind(root_.get(), [](const Node& n) { return n.kind == Node::Kind::kVisible; });
}

bool Predicate::needs_positions() const {
  return UsesKind(root_.get(), [](const Node& n) {
    return n.kind == Node::Kind::kOn || n.kind == Node::Kind::kInside ||
           n.kind == Node::Kind::kVisible ||
           (n.kind == Node::Kind::kCompare && n.quantity == Node::Quantity::kDistance);
  });
}

}  // namespace replan
