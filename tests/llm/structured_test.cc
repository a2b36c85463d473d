#include "replan/llm/structured.h"

#include <gtest/gtest.h>

namespace replan {
namespace {

const nlohmann::json kSchema = nlohmann::json::parse(R"({
  "type": "object",
  "properties": {"answer": {"type": "string", "enum": ["yes", "no"]},
                 "confidence": {"type": "number", "minimum": 0, "maximum": 1},
                 "objects": {"type": "array", "items": {"type": "string"}}},
  "required": ["answer", "confidence"],
  "additionalProperties": false})");

TEST(ExtractJson, ReadsPlainFencedAndProseWrappedAnswers) {
  EXPECT_EQ((*ExtractJson(R"({"a": 1})"))["a"], 1);
  EXPECT_EQ((*ExtractJson("Here you go:\n```json\n{\"a\": 2}\n```\nHope it helps."))["a"], 2);
  EXPECT_EQ((*ExtractJson("```\n{\"a\": 3}\n```"))["a"], 3);
  EXPECT_EQ((*ExtractJson("Sure! The answer is {\"a\": {\"b\": \"}\"}} as requested."))["a"]["b"],
            "}");
  EXPECT_EQ((*ExtractJson("<think>maybe {\"a\": 0}?</think>{\"a\": 4}"))["a"], 4);
  EXPECT_TRUE(ExtractJson("[1, 2]")->is_array());
}

// An answer of unbalanced brackets used to take time quadratic in its length (64 KB of '[': about
// two minutes a call); the starts tried are bounded, so a few MB are read in moments.
TEST(ExtractJson, AnAnswerOfUnbalancedBracketsEndsWithNoJson) {
  EXPECT_EQ(ExtractJson(std::string(1 << 20, '[')), std::nullopt);
  EXPECT_EQ(ExtractJson("{" + std::string(1 << 20, '[')), std::nullopt);
  // A few stray brackets in prose before the object are still passed over.
  EXPECT_EQ(ExtractJson("see [a] and [b: {x} then {\"a\": 1}"), nlohmann::json({{"a", 1}}));
}

TEST(ExtractJson, SkipsBracesThatAreNotJson) {
  EXPECT_EQ((*ExtractJson("Use {braces} like this: {\"a\": 5}"))["a"], 5);
  EXPECT_FALSE(ExtractJson("no json here").has_value());
  EXPECT_FALSE(ExtractJson("{\"a\": 1").has_value());  // Truncated.
}

TEST(ValidateJson, AcceptsConformingAndNamesThePathOfViolations) {
  EXPECT_EQ(ValidateJson(kSchema, {{"answer", "yes"}, {"confidence", 0.8}}), "");
  EXPECT_NE(ValidateJson(kSchema, {{"answer", "yes"}}).find("confidence"), std::string::npos);
  EXPECT_NE(ValidateJson(kSchema, {{"answer", "maybe"}, {"confidence", 1}}).find("$.answer"),
            std::string::npos);
  EXPECT_NE(ValidateJson(kSchema, {{"answer", "no"}, {"confidence", 2}}).find("maximum"),
            std::string::npos);
  EXPECT_NE(
      ValidateJson(kSchema, {{"answer", "no"}, {"confidence", 1}, {"x", 1}}).find("unexpected"),
      std::string::npos);
  EXPECT_NE(ValidateJson(kSchema, nlohmann::json::parse(
                                      R"({"answer":"no","confidence":1,"objects":["a",2]})"))
                .find("$.objects[1]"),
            std::string::npos);
}

TEST(ParseStructuredAnswer, SaysWhyAnAnswerIsUnusable) {
  std::optional<nlohmann::json> json;
  EXPECT_EQ(ParseStructuredAnswer(R"({"answer":"no","confidence":0.1})", kSchema, &json), "");
  ASSERT_TRUE(json.has_value());
  EXPECT_NE(ParseStructuredAnswer("I cannot tell.", kSchema, &json).find("no JSON"),
            std::string::npos);
  EXPECT_FALSE(json.has_value());
}

}  // namespace
}  // namespace replan
