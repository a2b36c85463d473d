#include "replan/llm/structured.h"

#include <fmt/format.h>

#include <vector>

#include "replan/common/jsonl.h"

namespace replan {
namespace {

std::optional<nlohmann::json> ParseContainer(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !(j.is_object() || j.is_array())) return std::nullopt;
  return j;
}

// The end (one past) of the balanced {...} or [...] that starts at `begin`, or npos.
size_t BalancedEnd(const std::string& text, size_t begin) {
  std::vector<char> stack;
  bool in_string = false;
  for (size_t i = begin; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      stack.push_back(c == '{' ? '}' : ']');
    } else if (c == '}' || c == ']') {
      if (stack.empty() || stack.back() != c) return std::string::npos;
      stack.pop_back();
      if (stack.empty()) return i + 1;
    }
  }
  return std::string::npos;
}

std::string StripThinking(std::string text) {
  for (size_t open = text.find("<think>"); open != std::string::npos; open = text.find("<think>")) {
    size_t close = text.find("</think>", open);
    if (close == std::string::npos) {
      text.erase(open);
      break;
    }
    text.erase(open, close + 8 - open);
  }
  return text;
}

std::string TypeOf(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "boolean";
  if (v.is_number_integer() || v.is_number_unsigned()) return "integer";
  if (v.is_number()) return "number";
  if (v.is_string()) return "string";
  if (v.is_array()) return "array";
  return "object";
}

bool TypeMatches(const std::string& type, const nlohmann::json& v) {
  std::string actual = TypeOf(v);
  if (type == actual) return true;
  if (type == "number" && actual == "integer") return true;
  // 2.0 is an integer in JSON Schema.
  return type == "integer" && v.is_number_float() &&
         v.get<double>() == static_cast<int64_t>(v.get<double>());
}

std::string Validate(const nlohmann::json& schema, const nlohmann::json& v,
                     const std::string& path) {
  if (!schema.is_object()) return "";
  if (schema.contains("type")) {
    const auto& type = schema["type"];
    bool ok = false;
    if (type.is_string()) {
      ok = TypeMatches(type.get<std::string>(), v);
    } else if (type.is_array()) {
      for (const auto& t : type) ok = ok || (t.is_string() && TypeMatches(t.get<std::string>(), v));
    } else {
      ok = true;
    }
    if (!ok) return fmt::format("{}: expected {}, got {}", path, DumpJson(type), TypeOf(v));
  }
  if (schema.contains("enum") && schema["enum"].is_array()) {
    bool found = false;
    for (const auto& option : schema["enum"]) found = found || option == v;
    if (!found)
      return fmt::format("{}: {} is not one of {}", path, DumpJson(v), DumpJson(schema["enum"]));
  }
  if (v.is_number()) {
    if (schema.contains("minimum") && v.get<double>() < schema["minimum"].get<double>()) {
      return fmt::format("{}: {} is below the minimum {}", path, DumpJson(v),
                         DumpJson(schema["minimum"]));
    }
    if (schema.contains("maximum") && v.get<double>() > schema["maximum"].get<double>()) {
      return fmt::format("{}: {} is above the maximum {}", path, DumpJson(v),
                         DumpJson(schema["maximum"]));
    }
  }
  if (v.is_object()) {
    if (schema.contains("required") && schema["required"].is_array()) {
      for (const auto& name : schema["required"]) {
        if (name.is_string() && !v.contains(name.get<std::string>())) {
          return fmt::format("{}: missing required property \"{}\"", path, name.get<std::string>());
        }
      }
    }
    const nlohmann::json* properties =
        schema.contains("properties") && schema["properties"].is_object() ? &schema["properties"]
                                                                          : nullptr;
    bool closed =
        schema.contains("additionalProperties") && schema["additionalProperties"] == false;
    for (const auto& [name, child] : v.items()) {
      if (properties != nullptr && properties->contains(name)) {
        std::string error = Validate((*properties)[name], child, path + "." + name);
        if (!error.empty()) return error;
      } else if (closed) {
        return fmt::format("{}: unexpected property \"{}\"", path, name);
      }
    }
  }
  if (v.is_array()) {
    if (schema.contains("minItems") && v.size() < schema["minItems"].get<size_t>()) {
      return fmt::format("{}: {} items, at least {} expected", path, v.size(),
                         DumpJson(schema["minItems"]));
    }
    if (schema.contains("maxItems") && v.size() > schema["maxItems"].get<size_t>()) {
      return fmt::format("{}: {} items, at most {} expected", path, v.size(),
                         DumpJson(schema["maxItems"]));
    }
    if (schema.contains("items")) {
      for (size_t i = 0; i < v.size(); ++i) {
        std::string error = Validate(schema["items"], v[i], fmt::format("{}[{}]", path, i));
        if (!error.empty()) return error;
      }
    }
  }
  return "";
}

}  // namespace

std::optional<nlohmann::json> ExtractJson(const std::string& raw) {
  std::string text = StripThinking(raw);
  // 1. Fenced blocks, ```json first, then any ``` block.
  for (size_t open = text.find("```"); open != std::string::npos;
       open = text.find("```", open + 3)) {
    size_t body = text.find('\n', open);
    if (body == std::string::npos) break;
    size_t close = text.find("```", body);
    if (close == std::string::npos) break;
    if (auto j = ParseContainer(text.substr(body + 1, close - body - 1))) return j;
    open = close;
  }
  // 2. The whole text.
  if (auto j = ParseContainer(text)) return j;
  // 3. A balanced object or array after prose. Each start scans to its end, so the starts tried
  // are bounded: an answer of unbalanced brackets would otherwise take time quadratic in its
  // length.
  constexpr int kMaxStarts = 64;
  int starts = 0;
  for (size_t begin = text.find_first_of("{["); begin != std::string::npos && starts < kMaxStarts;
       begin = text.find_first_of("{[", begin + 1), ++starts) {
    size_t end = BalancedEnd(text, begin);
    if (end == std::string::npos) continue;
    if (auto j = ParseContainer(text.substr(begin, end - begin))) return j;
  }
  return std::nullopt;
}

std::string ValidateJson(const nlohmann::json& schema, const nlohmann::json& value) {
  return Validate(schema, value, "$");
}

std::string SchemaInstruction(const nlohmann::json& schema) {
  return "Answer with only one JSON object that follows this JSON Schema, without prose or code "
         "fences:\n" +
         DumpJson(schema);
}

std::string ParseStructuredAnswer(const std::string& text, const nlohmann::json& schema,
                                  std::optional<nlohmann::json>* json) {
  json->reset();
  auto parsed = ExtractJson(text);
  if (!parsed) return "the answer contains no JSON object";
  std::string error = ValidateJson(schema, *parsed);
  if (!error.empty()) return "the answer does not follow the schema: " + error;
  *json = std::move(parsed);
  return "";
}

}  // namespace replan
