// Shared set-up of the reasoner's tests: the catalogue of a task's scene and the knowledge base.
#pragma once

#include <string>
#include <vector>

#include "replan/agent/world_executor.h"
#include "replan/bench/task.h"
#include "replan/reasoner/offline_roles.h"

namespace replan::reasoner::testing {

inline const KnowledgeBase& Kb() {
  static const KnowledgeBase kb = KnowledgeBase::Load(KnowledgeBase::DefaultDir());
  return kb;
}

// The catalogue entries of `task`'s scene with seed 0's colours.
inline std::vector<ObjectEntry> ObjectsOf(const std::string& task) {
  return WorldExecutor(LoadTask(task), 0).Objects();
}

inline void SetColour(std::vector<ObjectEntry>& objects, const std::string& name,
                      const std::string& colour) {
  for (auto& o : objects) {
    if (o.name == name) o.colour = colour;
  }
}

}  // namespace replan::reasoner::testing
