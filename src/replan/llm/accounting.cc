#include "replan/llm/accounting.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace replan {

PriceTable PriceTable::Load(const std::string& path) {
  PriceTable table;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ChatError(ChatErrorKind::kConfig, fmt::format("price table {}: {}", path, e.what()));
  }
  if (!root.IsMap()) {
    throw ChatError(ChatErrorKind::kConfig,
                    fmt::format("price table {}: expected a map of model names", path));
  }
  for (const auto& entry : root) {
    std::string name = entry.first.as<std::string>();
    const YAML::Node& node = entry.second;
    if (!node.IsMap() || !node["input_usd_per_mtok"] || !node["output_usd_per_mtok"]) {
      throw ChatError(ChatErrorKind::kConfig,
                      fmt::format("price table {}: entry '{}' needs input_usd_per_mtok and "
                                  "output_usd_per_mtok",
                                  path, name));
    }
    try {
      table.Set(name, Price{node["input_usd_per_mtok"].as<double>(),
                            node["output_usd_per_mtok"].as<double>()});
    } catch (const YAML::Exception&) {
      throw ChatError(
          ChatErrorKind::kConfig,
          fmt::format("price table {}: entry '{}' has a price that is not a number", path, name));
    }
  }
  return table;
}

void PriceTable::Set(const std::string& name, Price price) { prices_[name] = price; }

std::optional<Price> PriceTable::Find(const std::string& model_name) const {
  if (auto it = prices_.find(model_name); it != prices_.end()) return it->second;
  size_t colon = model_name.find(':');
  if (colon != std::string::npos) {
    if (auto it = prices_.find(model_name.substr(colon + 1)); it != prices_.end())
      return it->second;
  }
  return std::nullopt;
}

std::optional<double> PriceTable::CostUsd(const std::string& model_name, int64_t input_tokens,
                                          int64_t output_tokens) const {
  auto price = Find(model_name);
  if (!price) return std::nullopt;
  return (input_tokens * price->input_usd_per_mtok + output_tokens * price->output_usd_per_mtok) /
         1e6;
}

void UsageLedger::Record(const Usage& usage) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++totals_.calls;
  totals_.latency_s += usage.latency_s;
  totals_.retries += usage.retries;
  if (usage.cache_hit) {
    ++totals_.cache_hits;
    return;
  }
  totals_.input_tokens += usage.input_tokens;
  totals_.output_tokens += usage.output_tokens;
  if (usage.cost_usd) {
    totals_.cost_usd += *usage.cost_usd;
  } else {
    totals_.cost_complete = false;
  }
}

void UsageLedger::RecordFailure() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++totals_.failures;
}

UsageTotals UsageLedger::Totals() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return totals_;
}

std::string FormatUsage(const Usage& usage) {
  std::string cost = usage.cost_usd ? fmt::format("${:.6f}", *usage.cost_usd) : "cost unknown";
  return fmt::format("in {} tok, out {} tok, {:.2f} s, {} retr{}, cache {}, {}", usage.input_tokens,
                     usage.output_tokens, usage.latency_s, usage.retries,
                     usage.retries == 1 ? "y" : "ies", usage.cache_hit ? "hit" : "miss", cost);
}

std::string FormatTotals(const UsageTotals& t) {
  std::string cost = t.cost_complete  ? fmt::format("${:.6f}", t.cost_usd)
                     : t.cost_usd > 0 ? fmt::format("${:.6f} (some calls unpriced)", t.cost_usd)
                                      : "cost unknown";
  return fmt::format(
      "{} calls ({} cache hits, {} failed), in {} tok, out {} tok, {} retries, {:.2f} s, {}",
      t.calls, t.cache_hits, t.failures, t.input_tokens, t.output_tokens, t.retries, t.latency_s,
      cost);
}

MeteredChatModel::MeteredChatModel(std::unique_ptr<ChatModel> inner,
                                   std::shared_ptr<const PriceTable> prices,
                                   std::shared_ptr<UsageLedger> ledger)
    : inner_(std::move(inner)), prices_(std::move(prices)), ledger_(std::move(ledger)) {}

ChatResponse MeteredChatModel::Complete(const ChatRequest& request) {
  ChatResponse response;
  try {
    response = inner_->Complete(request);
  } catch (...) {
    if (ledger_) ledger_->RecordFailure();
    throw;
  }
  if (!response.usage.cache_hit && prices_) {
    response.usage.cost_usd =
        prices_->CostUsd(Name(), response.usage.input_tokens, response.usage.output_tokens);
  }
  if (ledger_) ledger_->Record(response.usage);
  return response;
}

}  // namespace replan
