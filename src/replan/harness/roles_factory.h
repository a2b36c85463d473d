// Builds the roles of one run for a backend (language models or the offline reasoner) and a
// method; which roles a method calls is MethodUses' rule, applied here and in the loop alike.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "replan/agent/replan_loop.h"
#include "replan/agent/roles.h"
#include "replan/agent/run_context.h"

namespace replan {

class ChatModel;

enum class Backend { kLlm, kOffline };
// "llm", "offline".
const char* BackendName(Backend backend);

struct RoleOptions {
  Backend backend = Backend::kOffline;
  Method method = Method::kReplan;
  ChatModel* model = nullptr;    // kLlm: the text model (must outlive the roles)
  ChatModel* vision = nullptr;   // kLlm: the model for calls with an image; null: `model`
  std::vector<ObjectEntry> objects;  // kOffline: the scene's catalogue with this run's colours
  std::string knowledge_dir;     // kOffline: the reasoner's data folder ("": the default)
  int perceiver_variants = 6;    // K: worded questions (llm) or perturbed views (offline)
};

// The roles of one run and what they own.
class RoleSet {
 public:
  virtual ~RoleSet() = default;
  // Pointers for the loop; a role the method does not call is null.
  virtual Roles roles() const = 0;
};

// Throws InputError when the options do not fit (a language-model backend without a model).
std::unique_ptr<RoleSet> MakeRoles(const RoleOptions& options, RunContext& context);

}  // namespace replan
