// The parsed form of a Predicate, shared by the parser and the evaluator.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "replan/bench/predicate.h"

namespace replan {

struct Predicate::Node {
  enum class Kind { kTrue, kFalse, kAnd, kOr, kNot, kCompare, kOn, kInside, kVisible, kSameColour };
  enum class Quantity { kJoint, kFraction, kDistance };  // the left side of a comparison
  enum class Op { kLess, kLessEqual, kGreater, kGreaterEqual };

  Kind kind = Kind::kTrue;
  // Operands: two or more for and/or (a chain `p and q and r` is one node), one for not.
  std::vector<std::shared_ptr<const Node>> operands;

  // kCompare: quantity op value.
  Quantity quantity = Quantity::kJoint;
  Op op = Op::kGreaterEqual;
  double value = 0;
  const Articulation* articulation = nullptr;  // joint(), fraction()
  PointRef point_a, point_b;                   // distance()

  // on, inside, visible, same_colour: object indices (b = -1 for visible).
  int object_a = -1, object_b = -1;
  ObjectBox box_a, box_b;
  int inside_site = -1;  // inside(): b's `inside` part's site, or -1 to use b's box
  int min_pixels = 0;    // visible()
  PredicateSettings settings;
};

}  // namespace replan
