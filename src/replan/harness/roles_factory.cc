#include "replan/harness/roles_factory.h"

#include <fmt/format.h>

#include "replan/agent/llm_roles.h"
#include "replan/agent/role_call.h"
#include "replan/common/error.h"
#include "replan/reasoner/offline_roles.h"

namespace replan {

namespace {

class LlmRoleSet : public RoleSet {
 public:
  LlmRoleSet(const RoleOptions& o, RunContext& run) : context_(*o.model, run) {
    if (o.vision) context_.SetVisionModel(*o.vision);
    translator_ = std::make_unique<LlmTranslator>(context_);
    if (MethodUses(o.method, Role::kPlanner)) planner_ = std::make_unique<LlmPlanner>(context_);
    if (MethodUses(o.method, Role::kPerceiver)) {
      perceiver_ = std::make_unique<LlmPerceiver>(context_, o.perceiver_variants);
    }
    if (MethodUses(o.method, Role::kVerifier)) verifier_ = std::make_unique<LlmVerifier>(context_);
  }
  Roles roles() const override {
    return {planner_.get(), perceiver_.get(), translator_.get(), verifier_.get()};
  }

 private:
  RoleContext context_;
  std::unique_ptr<LlmPlanner> planner_;
  std::unique_ptr<LlmPerceiver> perceiver_;
  std::unique_ptr<LlmTranslator> translator_;
  std::unique_ptr<LlmVerifier> verifier_;
};

class OfflineRoleSet : public RoleSet {
 public:
  OfflineRoleSet(const RoleOptions& o, RunContext& run)
      : reasoner_(o.objects, reasoner::KnowledgeBase::Load(
                                 o.knowledge_dir.empty() ? reasoner::KnowledgeBase::DefaultDir()
                                                         : std::filesystem::path(o.knowledge_dir))) {
    translator_ = std::make_unique<reasoner::OfflineTranslator>(reasoner_, run);
    if (MethodUses(o.method, Role::kPlanner)) {
      planner_ = std::make_unique<reasoner::OfflinePlanner>(reasoner_, run);
    }
    if (MethodUses(o.method, Role::kPerceiver)) {
      perceiver_ = std::make_unique<reasoner::OfflinePerceiver>(reasoner_, run, o.perceiver_variants);
    }
    if (MethodUses(o.method, Role::kVerifier)) {
      verifier_ = std::make_unique<reasoner::OfflineVerifier>(reasoner_, run);
    }
  }
  Roles roles() const override {
    return {planner_.get(), perceiver_.get(), translator_.get(), verifier_.get()};
  }

 private:
  reasoner::Reasoner reasoner_;
  std::unique_ptr<reasoner::OfflinePlanner> planner_;
  std::unique_ptr<reasoner::OfflinePerceiver> perceiver_;
  std::unique_ptr<reasoner::OfflineTranslator> translator_;
  std::unique_ptr<reasoner::OfflineVerifier> verifier_;
};

}  // namespace

const char* BackendName(Backend backend) {
  return backend == Backend::kLlm ? "llm" : "offline";
}

std::unique_ptr<RoleSet> MakeRoles(const RoleOptions& options, RunContext& context) {
  if (options.backend == Backend::kLlm) {
    if (!options.model) throw InputError("the language-model backend needs a model (--llm SPEC)");
    return std::make_unique<LlmRoleSet>(options, context);
  }
  if (options.objects.empty()) throw InputError("the offline backend needs the scene's catalogue");
  return std::make_unique<OfflineRoleSet>(options, context);
}

}  // namespace replan
