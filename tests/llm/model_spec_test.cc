#include "replan/llm/model_spec.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "replan/llm/chat_model.h"
#include "replan/llm/factory.h"

namespace replan {
namespace {

TEST(ModelSpec, ParsesProviderModelBaseUrlAndOptions) {
  ModelSpec a = ParseModelSpec("openai:gpt-4o");
  EXPECT_EQ(a.protocol, Protocol::kOpenAi);
  EXPECT_EQ(a.model, "gpt-4o");
  EXPECT_EQ(a.base_url, "https://api.openai.com/v1");
  EXPECT_TRUE(a.IsPublicApi());

  ModelSpec b =
      ParseModelSpec("openai:qwen2.5-vl@http://localhost:8000/v1/?key_env=MY_KEY&retries=4");
  EXPECT_EQ(b.model, "qwen2.5-vl");
  EXPECT_EQ(b.base_url, "http://localhost:8000/v1");
  EXPECT_EQ(b.Option("key_env"), "MY_KEY");
  EXPECT_EQ(b.Option("retries"), "4");
  EXPECT_FALSE(b.IsPublicApi());

  ModelSpec c = ParseModelSpec("ollama:qwen2.5vl:7b");
  EXPECT_EQ(c.model, "qwen2.5vl:7b");
  EXPECT_EQ(c.base_url, "http://localhost:11434/v1");
  EXPECT_EQ(c.Name(), "ollama:qwen2.5vl:7b");

  EXPECT_EQ(ParseModelSpec("anthropic:claude-x").base_url, "https://api.anthropic.com");
  EXPECT_EQ(ParseModelSpec("openai:m@http://127.0.0.1:9000").base_url, "http://127.0.0.1:9000/v1");
}

TEST(ModelSpec, RejectsBadSpecsWithTheAcceptedForm) {
  for (const char* bad :
       {"gpt-4o", "mistral:x", "openai:", "openai:m@localhost:8000", "openai:m?keyenv=X"}) {
    try {
      ParseModelSpec(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ChatError& e) {
      EXPECT_EQ(e.kind(), ChatErrorKind::kConfig);
      EXPECT_NE(std::string(e.what()).find("PROVIDER:MODEL"), std::string::npos) << e.what();
    }
  }
  try {
    ParseModelSpec("openai:m?keyenv=X");
  } catch (const ChatError& e) {
    EXPECT_NE(std::string(e.what()).find("key_env"), std::string::npos) << e.what();
  }
}

TEST(ApiKey, MissingKeyForThePublicApiIsAClearError) {
  unsetenv("OPENAI_API_KEY");
  try {
    MakeChatModel("openai:gpt-4o");
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kConfig);
    EXPECT_NE(std::string(e.what()).find("OPENAI_API_KEY"), std::string::npos);
  }
  unsetenv("ANTHROPIC_API_KEY");
  EXPECT_THROW(MakeChatModel("anthropic:claude-x"), ChatError);
}

TEST(ApiKey, LocalServersNeedNoKeyAndNeverGetThePublicOne) {
  setenv("OPENAI_API_KEY", "sk-public-key-should-stay-home", 1);
  std::string key_env;
  EXPECT_EQ(ResolveApiKey(ParseModelSpec("vllm:qwen"), &key_env), "");
  EXPECT_EQ(key_env, "");
  EXPECT_EQ(ResolveApiKey(ParseModelSpec("openai:gpt-4o"), &key_env),
            "sk-public-key-should-stay-home");
  EXPECT_EQ(key_env, "OPENAI_API_KEY");
  unsetenv("OPENAI_API_KEY");
}

TEST(ApiKey, ANamedVariableIsUsedAndMustBeSet) {
  setenv("REPLAN_SPEC_TEST_KEY", "local-secret", 1);
  std::string key_env;
  EXPECT_EQ(ResolveApiKey(ParseModelSpec("openai:m@http://h:1/v1?key_env=REPLAN_SPEC_TEST_KEY"),
                          &key_env),
            "local-secret");
  EXPECT_EQ(key_env, "REPLAN_SPEC_TEST_KEY");
  unsetenv("REPLAN_SPEC_TEST_KEY");
  try {
    ResolveApiKey(ParseModelSpec("openai:m@http://h:1/v1?key_env=REPLAN_SPEC_TEST_KEY"), &key_env);
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_NE(std::string(e.what()).find("REPLAN_SPEC_TEST_KEY"), std::string::npos);
  }
}

TEST(ApiKey, ReplayNeedsNoKey) {
  unsetenv("OPENAI_API_KEY");
  ChatModelOptions options;
  options.cache_mode = CacheMode::kReplay;
  EXPECT_NO_THROW(MakeChatModel("openai:gpt-4o", options));
}

}  // namespace
}  // namespace replan
