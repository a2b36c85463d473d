// Token and cost accounting per call and per run.
#include "replan/llm/accounting.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_util.h"

namespace replan {
namespace {

namespace fs = std::filesystem;
using namespace replan::testing;

TEST(PriceTable, LoadsYamlAndMatchesProviderOrBareNames) {
  fs::path path =
      fs::temp_directory_path() / ("replan-prices-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path)
      << "openai:test-model:\n  input_usd_per_mtok: 2.5\n  output_usd_per_mtok: 10\n"
         "claude-test:\n  input_usd_per_mtok: 3\n  output_usd_per_mtok: 15\n";
  PriceTable table = PriceTable::Load(path.string());
  EXPECT_DOUBLE_EQ(*table.CostUsd("openai:test-model", 1000000, 100000), 3.5);
  EXPECT_DOUBLE_EQ(*table.CostUsd("anthropic:claude-test", 1000, 0), 0.003);
  EXPECT_FALSE(table.CostUsd("openai:other", 1, 1).has_value());
  std::ofstream(path) << "openai:test-model:\n  input_usd_per_mtok: 2.5\n";
  try {
    PriceTable::Load(path.string());
    FAIL() << "no error";
  } catch (const ChatError& e) {
    EXPECT_NE(std::string(e.what()).find("output_usd_per_mtok"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(UsageLedger, SumsARunWithCostsCacheHitsAndFailures) {
  FakeServer server;
  server.Enqueue({500, OpenAiError("oops", "server_error", "")});
  server.Enqueue({200, OpenAiAnswer("one")});
  server.Enqueue({200, OpenAiAnswer("two")});
  server.Enqueue({401, OpenAiError("bad key", "invalid_request_error", "invalid_api_key")});
  fs::path dir = fs::temp_directory_path() / ("replan-ledger-cache-" + std::to_string(::getpid()));
  fs::remove_all(dir);

  auto prices = std::make_shared<PriceTable>();
  prices->Set("openai:test-model", Price{2.5, 10.0});
  auto ledger = std::make_shared<UsageLedger>();
  ChatModelOptions options = FastOptions();
  options.prices = prices;
  options.ledger = ledger;
  options.cache_mode = CacheMode::kReadWrite;
  options.cache_dir = dir.string();
  auto model = MakeChatModel(OpenAiSpec(server), options);

  ChatRequest a, b, c;
  a.messages = {ChatMessage::User("a")};
  b.messages = {ChatMessage::User("b")};
  c.messages = {ChatMessage::User("c")};
  ChatResponse first = model->Complete(a);
  EXPECT_EQ(first.usage.retries, 1);
  ASSERT_TRUE(first.usage.cost_usd.has_value());
  EXPECT_DOUBLE_EQ(*first.usage.cost_usd, (123 * 2.5 + 20 * 10.0) / 1e6);
  model->Complete(b);
  ChatResponse hit = model->Complete(a);
  EXPECT_TRUE(hit.usage.cache_hit);
  EXPECT_DOUBLE_EQ(*hit.usage.cost_usd, 0.0);
  EXPECT_THROW(model->Complete(c), ChatError);

  UsageTotals totals = ledger->Totals();
  EXPECT_EQ(totals.calls, 3);
  EXPECT_EQ(totals.cache_hits, 1);
  EXPECT_EQ(totals.failures, 1);
  EXPECT_EQ(totals.input_tokens, 246);
  EXPECT_EQ(totals.output_tokens, 40);
  EXPECT_EQ(totals.retries, 1);
  EXPECT_TRUE(totals.cost_complete);
  EXPECT_DOUBLE_EQ(totals.cost_usd, 2 * (123 * 2.5 + 20 * 10.0) / 1e6);
  EXPECT_NE(FormatTotals(totals).find("1 cache hits"), std::string::npos) << FormatTotals(totals);
  EXPECT_NE(FormatUsage(first.usage).find("in 123 tok, out 20 tok"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace replan
