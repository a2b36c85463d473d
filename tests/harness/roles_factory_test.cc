// One factory builds the roles of a run: for every backend and method exactly the roles the
// method calls (MethodUses), and a clear error when a backend lacks what it needs.
#include "replan/harness/roles_factory.h"

#include <gtest/gtest.h>

#include "../agent/fakes.h"
#include "replan/agent/world_executor.h"
#include "replan/bench/task.h"
#include "replan/common/error.h"

namespace replan {
namespace {

TEST(MakeRoles, EachMethodGetsExactlyTheRolesItCalls) {
  const auto objects = WorldExecutor(LoadTask("t3"), 0).Objects();
  testing::ScriptedModel model;
  Trace trace;
  RunContext context(trace);
  for (Backend backend : {Backend::kOffline, Backend::kLlm}) {
    for (Method method : {Method::kReplan, Method::kNoVerifier, Method::kNoPerceiver,
                          Method::kNoReplan, Method::kL2r}) {
      RoleOptions options;
      options.backend = backend;
      options.method = method;
      options.model = &model;
      options.objects = objects;
      auto set = MakeRoles(options, context);
      const Roles roles = set->roles();
      const std::string what = std::string(BackendName(backend)) + " " + MethodName(method);
      EXPECT_EQ(roles.planner != nullptr, MethodUses(method, Role::kPlanner)) << what;
      EXPECT_EQ(roles.perceiver != nullptr, MethodUses(method, Role::kPerceiver)) << what;
      EXPECT_NE(roles.translator, nullptr) << what;
      EXPECT_EQ(roles.verifier != nullptr, MethodUses(method, Role::kVerifier)) << what;
    }
  }
}

TEST(MakeRoles, ABackendWithoutWhatItNeedsIsAnError) {
  Trace trace;
  RunContext context(trace);
  RoleOptions llm;
  llm.backend = Backend::kLlm;
  EXPECT_THROW(MakeRoles(llm, context), InputError);
  RoleOptions offline;
  offline.backend = Backend::kOffline;
  EXPECT_THROW(MakeRoles(offline, context), InputError);
  offline.objects = WorldExecutor(LoadTask("t1"), 0).Objects();
  offline.knowledge_dir = "/nonexistent/knowledge";
  EXPECT_THROW(MakeRoles(offline, context), InputError);
}

}  // namespace
}  // namespace replan
