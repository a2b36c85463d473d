// Token and cost accounting per call and per run.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "replan/llm/chat_model.h"

namespace replan {

// What a model costs, in US dollars per million tokens.
struct Price {
  double input_usd_per_mtok = 0.0;   // Prompt tokens.
  double output_usd_per_mtok = 0.0;  // Answer tokens.
};

// Prices by model name ("openai:gpt-4o", or just "gpt-4o" for any provider).
class PriceTable {
 public:
  // Reads a YAML (or JSON) map: NAME: {input_usd_per_mtok: X, output_usd_per_mtok: Y}.
  // Throws ChatError(kConfig) naming the file and entry on a bad file.
  static PriceTable Load(const std::string& path);

  // Sets the price of `name`.
  void Set(const std::string& name, Price price);
  // The price for `model_name` (provider:model, then the bare model), if listed.
  std::optional<Price> Find(const std::string& model_name) const;
  // The cost of a call with these token counts, if the model is listed.
  std::optional<double> CostUsd(const std::string& model_name, int64_t input_tokens,
                                int64_t output_tokens) const;

 private:
  std::map<std::string, Price> prices_;
};

// Sums over a run.
struct UsageTotals {
  int64_t calls = 0;          // Successful calls, cache hits included.
  int64_t failures = 0;       // Calls that threw.
  int64_t cache_hits = 0;     // Calls answered from the cache.
  int64_t input_tokens = 0;   // Prompt tokens of calls that went to a server.
  int64_t output_tokens = 0;  // Answer tokens of calls that went to a server.
  int64_t retries = 0;        // Extra HTTP attempts.
  double latency_s = 0.0;     // Summed call latency.
  double cost_usd = 0.0;      // Summed known cost.
  bool cost_complete = true;  // False when some server call had no price.
};

// Thread-safe run totals.
class UsageLedger {
 public:
  // Adds one successful call.
  void Record(const Usage& usage);
  // Counts one failed call.
  void RecordFailure();
  // A copy of the totals so far.
  UsageTotals Totals() const;

 private:
  mutable std::mutex mutex_;
  UsageTotals totals_;
};

// "in 123 tok, out 20 tok, 0.84 s, 1 retry, cache miss, $0.0005" for one call.
std::string FormatUsage(const Usage& usage);
// A one-line summary of run totals.
std::string FormatTotals(const UsageTotals& totals);

// Wraps a model: fills usage.cost_usd from the price table and records every call in a ledger.
class MeteredChatModel : public ChatModel {
 public:
  // Either pointer may be null.
  MeteredChatModel(std::unique_ptr<ChatModel> inner, std::shared_ptr<const PriceTable> prices,
                   std::shared_ptr<UsageLedger> ledger);

  // Calls `inner`, prices the answer and records it (or the failure).
  ChatResponse Complete(const ChatRequest& request) override;
  // The inner model's name.
  std::string Name() const override { return inner_->Name(); }

 private:
  std::unique_ptr<ChatModel> inner_;
  std::shared_ptr<const PriceTable> prices_;
  std::shared_ptr<UsageLedger> ledger_;
};

}  // namespace replan
