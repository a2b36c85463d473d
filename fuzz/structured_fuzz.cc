// Fuzzes the reading of model answers: JSON extraction from free text (fences, reasoning blocks,
// prose around an object) and the schema check, with schemas shaped like the roles' and with the
// extracted value used as a schema for itself (a hostile schema).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "fuzz_common.h"
#include "replan/llm/structured.h"

namespace {
using nlohmann::json;

json StringList(int min_items, int max_items) {
  return {{"type", "array"}, {"items", {{"type", "string"}}},
          {"minItems", min_items}, {"maxItems", max_items}};
}

json ObjectSchema(json properties) {
  json required = json::array();
  for (const auto& [key, value] : properties.items()) required.push_back(key);
  return {{"type", "object"}, {"properties", std::move(properties)},
          {"required", std::move(required)}, {"additionalProperties", false}};
}

const std::vector<json>& RoleSchemas() {
  static const std::vector<json> schemas = {
      ObjectSchema({{"reasoning", {{"type", "string"}}}, {"subtasks", StringList(1, 12)}}),
      ObjectSchema({{"accept", {{"type", "boolean"}}}, {"reason", {{"type", "string"}}}}),
      ObjectSchema({{"answer", {{"type", "string"}, {"enum", {"yes", "no", "unsure"}}}},
                    {"confidence", {{"type", "number"}, {"minimum", 0}, {"maximum", 1}}}}),
  };
  return schemas;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace replan;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors("structured answer", [&] {
    const std::optional<json> value = ExtractJson(text);
    for (const json& schema : RoleSchemas()) {
      std::optional<json> parsed;
      (void)ParseStructuredAnswer(text, schema, &parsed);
      if (value) (void)ValidateJson(schema, *value);
    }
    if (value) {
      (void)ValidateJson(*value, *value);
      (void)SchemaInstruction(*value);
    }
  });
  return 0;
}
