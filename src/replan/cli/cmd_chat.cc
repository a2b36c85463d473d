// `replan chat`: send one prompt (and images) to a model endpoint and print the answer and usage.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>

#include "replan/cli/commands.h"
#include "replan/common/error.h"
#include "replan/llm/factory.h"

namespace {

struct ChatOptions {
  std::string llm;
  std::vector<std::string> images;
  std::string system;
  std::string json_schema_file;
  std::string schema_name;
  std::string cache = "off";
  std::string cache_dir = "llm-cache";
  std::string prices_file;
  std::string prompt;
  double temperature = 0.0;
  int64_t seed = 1234;
  int max_tokens = 1024;
  double deadline_s = 0.0;
  int parallel = 1;
};

std::string ReadBinary(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw replan::InputError(fmt::format("cannot read {} '{}'", what, path));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The media type from the file's magic bytes; the APIs accept these four.
std::string ImageMediaType(const std::string& bytes, const std::string& path) {
  if (bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0) return "image/png";
  if (bytes.rfind("\xff\xd8\xff", 0) == 0) return "image/jpeg";
  if (bytes.rfind("GIF87a", 0) == 0 || bytes.rfind("GIF89a", 0) == 0) return "image/gif";
  if (bytes.size() > 12 && bytes.rfind("RIFF", 0) == 0 && bytes.compare(8, 4, "WEBP") == 0) {
    return "image/webp";
  }
  throw replan::InputError(fmt::format("image '{}' is not a PNG, JPEG, GIF or WebP file", path));
}

// A schema name the APIs accept ([a-zA-Z0-9_-], at most 64) from the file name.
std::string SchemaNameFromPath(const std::string& path) {
  std::string stem = path.substr(path.find_last_of('/') + 1);
  stem = stem.substr(0, stem.find('.'));
  std::string name;
  for (char c : stem) name += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  if (name.empty()) name = "answer";
  return name.substr(0, 64);
}

replan::ChatRequest BuildRequest(const ChatOptions& opts) {
  replan::ChatRequest request;
  request.system = opts.system;
  request.temperature = opts.temperature;
  request.seed = opts.seed;
  request.max_tokens = opts.max_tokens;
  request.deadline_s = opts.deadline_s;
  request.tag = "chat";
  replan::ChatMessage message;
  message.parts.push_back(replan::ContentPart::Text(opts.prompt));
  for (const auto& path : opts.images) {
    std::string bytes = ReadBinary(path, "image");
    std::string media_type = ImageMediaType(bytes, path);
    message.parts.push_back(replan::ContentPart::Image(std::move(bytes), media_type));
  }
  request.messages.push_back(std::move(message));
  if (!opts.json_schema_file.empty()) {
    std::string text = ReadBinary(opts.json_schema_file, "JSON schema file");
    nlohmann::json schema = nlohmann::json::parse(text, nullptr, false);
    if (schema.is_discarded() || !schema.is_object()) {
      throw replan::InputError(
          fmt::format("JSON schema file '{}' does not hold a JSON object", opts.json_schema_file));
    }
    std::string name =
        opts.schema_name.empty() ? SchemaNameFromPath(opts.json_schema_file) : opts.schema_name;
    request.json_schema = replan::JsonSchema{name, schema, true};
  }
  return request;
}

void PrintAnswer(const replan::ChatResponse& response, bool with_schema) {
  if (with_schema && response.json) {
    std::cout << response.json->dump(2) << "\n";
  } else {
    std::cout << response.text << "\n";
  }
  std::cout.flush();
  if (!response.refusal.empty()) std::cerr << "refusal: " << response.refusal << "\n";
  if (!response.json_error.empty()) std::cerr << "json: " << response.json_error << "\n";
  std::cerr << fmt::format(
      "finish: {}  model: {}{}{}\n", replan::FinishReasonName(response.finish_reason),
      response.model.empty() ? "?" : response.model,
      response.structured_mode.empty() ? "" : "  structured: " + response.structured_mode,
      response.request_id.empty() ? "" : "  request-id: " + response.request_id);
  std::cerr << "usage: " << replan::FormatUsage(response.usage) << "\n";
}

}  // namespace

REPLAN_COMMAND(Chat) {
  auto opts = std::make_shared<ChatOptions>();
  auto* sub = app.add_subcommand(
      "chat", "Send one prompt to a language model and print the answer and usage");
  sub->add_option("--llm", opts->llm,
                  "model spec PROVIDER:MODEL[@BASE_URL][?key_env=VAR&...] (see docs/models.md)")
      ->required();
  sub->add_option("--image", opts->images,
                  "image file (PNG, JPEG, GIF, WebP) to attach; repeatable")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--system", opts->system, "system prompt");
  sub->add_option("--json-schema", opts->json_schema_file,
                  "ask for JSON following the schema in this file");
  sub->add_option("--schema-name", opts->schema_name,
                  "schema name sent to the server (default: file name)");
  sub->add_option("--cache", opts->cache, "off|read-write|replay")->capture_default_str();
  sub->add_option("--cache-dir", opts->cache_dir, "directory of cache files")
      ->capture_default_str();
  sub->add_option("--prices", opts->prices_file, "price table (YAML) to report the cost");
  sub->add_option("--temperature", opts->temperature, "sampling temperature")
      ->capture_default_str();
  sub->add_option("--seed", opts->seed, "sampling seed")->capture_default_str();
  sub->add_option("--max-tokens", opts->max_tokens, "answer length limit")->capture_default_str();
  sub->add_option("--deadline", opts->deadline_s,
                  "total seconds for the call incl. retries (0 = none)")
      ->capture_default_str();
  sub->add_option("--parallel", opts->parallel, "send the prompt this many times at once")
      ->capture_default_str();
  sub->add_option("prompt", opts->prompt, "the user prompt")->required();
  return [opts]() -> int {
    replan::ChatModelOptions options;
    options.cache_mode = replan::ParseCacheMode(opts->cache);
    options.cache_dir = opts->cache_dir;
    options.ledger = std::make_shared<replan::UsageLedger>();
    if (!opts->prices_file.empty()) {
      options.prices =
          std::make_shared<replan::PriceTable>(replan::PriceTable::Load(opts->prices_file));
    }
    auto print_mutex = std::make_shared<std::mutex>();
    options.observer = [print_mutex](const replan::AttemptRecord& r) {
      if (r.error.empty()) return;
      std::lock_guard<std::mutex> lock(*print_mutex);
      std::cerr << fmt::format(
          "attempt {}: {}{}\n", r.attempt, r.error,
          r.wait_s > 0 ? fmt::format(" (retrying in {:.2f} s)", r.wait_s) : "");
    };
    auto model = replan::MakeChatModel(opts->llm, options);
    replan::ChatRequest request = BuildRequest(*opts);
    bool with_schema = request.json_schema.has_value();
    if (opts->parallel <= 1) {
      replan::ChatResponse response = model->Complete(request);
      PrintAnswer(response, with_schema);
      return response.Ok() ? 0 : 3;
    }
    std::vector<replan::ChatRequest> requests(opts->parallel, request);
    auto outcomes = replan::CompleteAll(*model, requests, opts->parallel);
    int failed = 0;
    for (size_t i = 0; i < outcomes.size(); ++i) {
      std::cerr << fmt::format("--- request {} of {}\n", i + 1, outcomes.size());
      if (outcomes[i].response) {
        PrintAnswer(*outcomes[i].response, with_schema);
        failed += outcomes[i].response->Ok() ? 0 : 1;
      } else {
        std::cerr << "error: " << outcomes[i].error->what() << "\n";
        ++failed;
      }
    }
    std::cerr << "total: " << replan::FormatTotals(options.ledger->Totals()) << "\n";
    return failed == 0 ? 0 : 3;
  };
}
