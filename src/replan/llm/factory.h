// Builds a ChatModel from a model spec: backend, cache and accounting layers.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "replan/llm/accounting.h"
#include "replan/llm/cache.h"
#include "replan/llm/chat_model.h"
#include "replan/llm/retry.h"

namespace replan {

// How the model is wrapped. Spec options (timeout_s, connect_timeout_s, deadline_s, retries,
// max_answer_bytes) override the matching fields here.
struct ChatModelOptions {
  double connect_timeout_s = 10.0;           // Connect timeout per attempt.
  double timeout_s = 120.0;                  // Total timeout per attempt.
  double deadline_s = 300.0;                 // Total time per call, retries included; 0 = none.
  size_t max_answer_bytes = 4 << 20;         // Answers above this fail (kTooLarge); 0 = no limit.
  RetryPolicy retry;                         // Retry counts and delays.
  AttemptObserver observer;                  // Sees every HTTP attempt (e.g. the trace).
  CacheMode cache_mode = CacheMode::kOff;    // off, read-write or replay.
  std::string cache_dir = "llm-cache";       // Where cache files live.
  std::shared_ptr<const PriceTable> prices;  // Optional: fills usage.cost_usd.
  std::shared_ptr<UsageLedger> ledger;       // Optional: run totals.
  const std::atomic<bool>* stop = nullptr;   // Optional: set, calls under way end (kInterrupted).
};

// A model for `spec` (see model_spec.h for the syntax), or "files:DIR[?timeout_s=N]" for the
// file relay (file_relay.h). Reads the key from the environment;
// in replay mode no key is needed. Throws ChatError(kConfig) on a bad spec or missing key.
// Every answer and error of the model it returns, and every cache file it writes, is cleaned of
// the values of OPENAI_API_KEY, ANTHROPIC_API_KEY and the spec's key_env variable and of
// anything shaped like a provider key.
std::unique_ptr<ChatModel> MakeChatModel(const std::string& spec,
                                         const ChatModelOptions& options = {});

}  // namespace replan
