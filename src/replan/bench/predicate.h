// The predicate language of task files: success conditions and the conditions that release locks.
//
//   joint(j) >= 1.4            fraction(j) >= 0.8          distance(a, b) < 0.05
//   on(a, b)   inside(a, b)    visible(a)   visible(a, 200)   same_colour(a, b)
//   not p   p and q   p or q   ( p )   true   false
//
// `j` is an articulation or an articulated object's name (its default articulation); `a`, `b` in
// distance() are points (objects, parts, palm), elsewhere objects. A predicate is parsed and its
// names resolved once against a Scene, then evaluated on any mjData of that scene's model.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "replan/common/error.h"
#include "replan/sim/scene.h"

namespace replan {

class Renderer;
class World;

// A parse or name error; column() is 1-based within the predicate text.
class PredicateError : public InputError {
 public:
  PredicateError(int column, const std::string& message)
      : InputError("column " + std::to_string(column) + ": " + message),
        column_(column),
        message_(message) {}
  int column() const { return column_; }
  const std::string& message() const { return message_; }  // without the column

 private:
  int column_;
  std::string message_;
};

// What a predicate is evaluated on.
struct PredicateContext {
  const mjModel* m = nullptr;    // the scene's model or a copy of it (e.g. the World's)
  const mjData* d = nullptr;     // positions as of its last kinematics
  Renderer* renderer = nullptr;  // needed by visible(); renders the scene camera
  // Per object index, the colour as the task reports it; null: the catalogue's colours.
  const std::vector<std::string>* colours = nullptr;
};

// Thresholds of the geometric functions.
struct PredicateSettings {
  double on_gap_m = 0.02;       // on(a, b): |a's bottom - b's top| at most this
  double inside_part_m = 0.05;  // inside(a, b): distance to b's `inside` part at most this
  int visible_min_pixels = 50;  // visible(a): segmentation pixels at the renderer's size
};

// How deeply a predicate may nest: each '(' and each 'not' opens a level (a chain
// `p and q and r ...` of any length is one level). Deeper text is a PredicateError, so parsing
// and evaluation never recurse without bound.
inline constexpr int kMaxPredicateDepth = 100;

class Predicate {
 public:
  // The predicate `true`.
  Predicate();
  // Parses `text` and resolves its names in `scene`, which must outlive the predicate. Throws
  // PredicateError naming the column, what was expected and the valid names.
  static Predicate Parse(const std::string& text, const Scene& scene,
                         PredicateSettings settings = {});

  // Evaluates on `ctx`; throws std::logic_error when visible() is used without a renderer.
  bool Evaluate(const PredicateContext& ctx) const;
  // Evaluates on the World's model and data (positions as of the last step).
  bool Evaluate(const World& world, Renderer* renderer = nullptr,
                const std::vector<std::string>* colours = nullptr) const;

  const std::string& text() const { return text_; }
  bool needs_renderer() const;   // uses visible()
  bool needs_positions() const;  // uses distance/on/inside/visible (not only joint values)

  // The function names the language knows, for messages.
  static const std::vector<std::string>& FunctionNames();

  struct Node;

 private:
  std::string text_;
  const Scene* scene_ = nullptr;
  std::shared_ptr<const Node> root_;
};

// An object's bounding box in its root body's frame: centre offset and half sizes (m).
struct ObjectBox {
  std::array<double, 3> centre{};
  std::array<double, 3> half{};
};

// The box of `object` at the model's reference pose (qpos0), half sizes as the catalogue's.
ObjectBox ObjectBoxOf(const Scene& scene, int object);

// World position of the box centre of `obj` in `d`, and its half height along world z.
std::array<double, 3> ObjectCentre(const mjData* d, const SceneObject& obj, const ObjectBox& box);
double ObjectHalfHeight(const mjData* d, const SceneObject& obj, const ObjectBox& box);

}  // namespace replan
