// The scene's catalogue as the reasoner reads it: objects with the affordances their categories
// give them, articulations, and which part serves what (the handle that opens a door, where a
// hand takes an object, the point inside a container).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "replan/agent/roles.h"
#include "replan/reasoner/knowledge.h"

namespace replan::reasoner {

struct ArticulationInfo {
  std::string name;     // full name, e.g. "wooden_cabinet_right_door"
  std::string object;   // its object
  std::string kind;     // "hinge" or "slide"
  double closed = 0, open = 0;
  double travel() const { return open > closed ? open - closed : closed - open; }
};

class Catalogue {
 public:
  // `kb` must outlive the catalogue.
  Catalogue(std::vector<ObjectEntry> objects, const KnowledgeBase& kb);

  const std::vector<ObjectEntry>& objects() const { return objects_; }
  const std::vector<ArticulationInfo>& articulations() const { return articulations_; }
  const KnowledgeBase& kb() const { return kb_; }
  const ObjectEntry* Find(const std::string& object) const;
  // An articulation by full name, or an articulated object's name (its first articulation).
  const ArticulationInfo* FindArticulation(const std::string& name) const;
  // The articulations of `object`, in catalogue order.
  std::vector<const ArticulationInfo*> ArticulationsOf(const std::string& object) const;
  // The object that `name` is or is a part or articulation of ("" when none).
  std::string ObjectOf(const std::string& name) const;
  // The category as the knowledge base knows it ("" when unknown).
  std::string CategoryOf(const std::string& object) const;

  // Whether `name` is of operator parameter type `type` (operators.yaml).
  bool Is(const std::string& name, const std::string& type) const;
  // Every name of `type`, in catalogue order.
  std::vector<std::string> OfType(const std::string& type) const;
  // Whether the object's category (or its parts) give it `affordance`.
  bool Affords(const std::string& object, const std::string& affordance) const;

  // The part a hand takes to move articulation (or actuator object) `name`: a grasp part of its
  // object sharing the most side words with it; the object itself when it has none.
  std::string HandleOf(const std::string& name) const;
  // Where the hand takes `object`: its grasp part sharing the most side words with `near`
  // (another name, may be ""), else its first grasp part, else the object itself.
  std::string GripOf(const std::string& object, const std::string& near = "") const;
  // The point inside container `object` (its inside part), else the object.
  std::string PlaceIn(const std::string& object) const;
  // The point on top of `object` (its top part), else its inside part, else "" (an object's
  // own point is its centre, which is no place to put anything).
  std::string PlaceOn(const std::string& object) const;
  // How many objects the description says it holds; 0 when it does not say.
  int Capacity(const std::string& object) const;

 private:
  // The words of `name` after its object's prefix: "wooden_cabinet_right_door" -> right, door.
  std::vector<std::string> LocalWords(const std::string& name) const;
  std::string PartWith(const std::string& object, const std::set<std::string>& words,
                       const std::string& near) const;

  std::vector<ObjectEntry> objects_;
  std::vector<ArticulationInfo> articulations_;
  const KnowledgeBase& kb_;
};

// Lower-case words of a text (letters and digits), e.g. "The red-block" -> the, red, block.
std::vector<std::string> Words(const std::string& text);

}  // namespace replan::reasoner
