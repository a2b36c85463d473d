#include "replan/llm/retry.h"

#include <gtest/gtest.h>

#include "replan/llm/redact.h"

namespace replan {
namespace {

HttpResponse Answer(int status, std::string body = "{}",
                    std::map<std::string, std::string> headers = {}) {
  HttpResponse r;
  r.status = status;
  r.body = std::move(body);
  r.headers = std::move(headers);
  return r;
}

TEST(ClassifyHttpError, RetriesTheSdkStatusesOnly) {
  for (int status : {408, 409, 429, 500, 502, 503, 529}) {
    EXPECT_TRUE(ClassifyHttpError(Answer(status)).retryable) << status;
  }
  for (int status : {400, 401, 403, 404, 413, 422}) {
    EXPECT_FALSE(ClassifyHttpError(Answer(status)).retryable) << status;
  }
}

TEST(ClassifyHttpError, ObeysXShouldRetry) {
  EXPECT_TRUE(ClassifyHttpError(Answer(400, "{}", {{"x-should-retry", "true"}})).retryable);
  EXPECT_FALSE(ClassifyHttpError(Answer(503, "{}", {{"x-should-retry", "false"}})).retryable);
}

TEST(ClassifyHttpError, QuotaAndBillingAreFatalWhateverTheHeaders) {
  auto quota = ClassifyHttpError(Answer(
      429, R"({"error":{"message":"You exceeded your current quota","type":"insufficient_quota",
                     "code":"insufficient_quota"}})",
      {{"x-should-retry", "true"}}));
  EXPECT_EQ(quota.kind, ChatErrorKind::kQuota);
  EXPECT_FALSE(quota.retryable);
  auto billing =
      ClassifyHttpError(Answer(400, R"({"type":"error","error":{"type":"invalid_request_error",
                     "message":"Your credit balance is too low to access the Anthropic API."}})"));
  EXPECT_EQ(billing.kind, ChatErrorKind::kQuota);
  EXPECT_EQ(
      ClassifyHttpError(Answer(402, R"({"type":"error","error":{"type":"billing_error"}})")).kind,
      ChatErrorKind::kQuota);
  auto rate = ClassifyHttpError(
      Answer(429, R"({"error":{"message":"slow down","code":"rate_limit_exceeded"}})"));
  EXPECT_EQ(rate.kind, ChatErrorKind::kRateLimited);
  EXPECT_TRUE(rate.retryable);
  EXPECT_EQ(rate.message, "slow down");
}

TEST(RetryDelay, PrefersRetryAfterMsThenRetryAfterThenBackoff) {
  RetryPolicy policy;
  EXPECT_DOUBLE_EQ(
      RetryDelaySeconds(Answer(429, "", {{"retry-after-ms", "250"}, {"retry-after", "3"}}), 0,
                        policy, 0.5),
      0.25);
  EXPECT_DOUBLE_EQ(RetryDelaySeconds(Answer(429, "", {{"retry-after", "3"}}), 0, policy, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(RetryDelaySeconds(Answer(500), 0, policy, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(RetryDelaySeconds(Answer(500), 2, policy, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(RetryDelaySeconds(Answer(500), 10, policy, 0.0), 8.0);
  EXPECT_DOUBLE_EQ(RetryDelaySeconds(Answer(500), 1, policy, 1.0), 0.75);
  // Values outside the sane window fall back to backoff.
  EXPECT_DOUBLE_EQ(RetryDelaySeconds(Answer(429, "", {{"retry-after", "600"}}), 0, policy, 0.0),
                   0.5);
}

TEST(RetryDelay, ReadsAnHttpDate) {
  std::time_t later = std::time(nullptr) + 5;
  char buffer[64];
  std::strftime(buffer, sizeof(buffer), "%a, %d %b %Y %H:%M:%S GMT", std::gmtime(&later));
  auto delay = ServerRetryDelaySeconds(Answer(429, "", {{"retry-after", buffer}}), 60);
  ASSERT_TRUE(delay.has_value());
  EXPECT_NEAR(*delay, 5.0, 1.1);
}

TEST(Redactor, RemovesTheSecretAndKeyShapedTokens) {
  Redactor redactor("my-very-secret-value");
  EXPECT_EQ(redactor.Redact("a my-very-secret-value b"), "a [redacted] b");
  EXPECT_EQ(redactor.Redact("Incorrect API key provided: sk-proj-****************abcd."),
            "Incorrect API key provided: [redacted].");
  EXPECT_EQ(redactor.Redact("task-sk-1 stays"), "task-sk-1 stays");
}

}  // namespace
}  // namespace replan
