// Structured output: getting JSON out of model text and checking it against a schema.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace replan {

// The first JSON object or array in `text` that parses: a ```json fenced block, the whole text,
// or a balanced {...}/[...] after leading prose. Reasoning blocks (<think>...</think>) are
// skipped. Returns nullopt when nothing parses.
std::optional<nlohmann::json> ExtractJson(const std::string& text);

// Checks `value` against the JSON Schema subset models are given: type, properties, required,
// additionalProperties:false, enum, items, minItems/maxItems, minimum/maximum. Returns "" when
// it conforms, else a message naming the JSON path of the first violation.
std::string ValidateJson(const nlohmann::json& schema, const nlohmann::json& value);

// The instruction appended to the system prompt when the server cannot constrain the output.
std::string SchemaInstruction(const nlohmann::json& schema);

// Parses `text` as the answer to a schema request: fills `json` or says why not in the return.
std::string ParseStructuredAnswer(const std::string& text, const nlohmann::json& schema,
                                  std::optional<nlohmann::json>* json);

}  // namespace replan
