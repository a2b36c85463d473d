// The response cache and the key hygiene of everything the client writes.
#include "replan/llm/cache.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "test_util.h"

namespace replan {
namespace {

namespace fs = std::filesystem;
using namespace replan::testing;

class CacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("replan-llm-cache-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  ChatModelOptions Options(CacheMode mode) {
    ChatModelOptions options = FastOptions();
    options.cache_mode = mode;
    options.cache_dir = dir_.string();
    return options;
  }

  static ChatRequest ImageRequest(const std::string& png) {
    ChatRequest request = SchemaRequest();
    request.tag = "perceiver";
    request.messages = {ChatMessage::UserWithImage("Is the lemon inside the bowl?", png)};
    return request;
  }

  static std::string ReadAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

TEST_F(CacheTest, AHitSendsNoRequestAndReturnsTheStoredAnswer) {
  FakeServer server;
  server.Enqueue({200, OpenAiAnswer(R"({"answer":"yes","confidence":0.8})")});
  auto model = MakeChatModel(OpenAiSpec(server), Options(CacheMode::kReadWrite));
  ChatResponse first = model->Complete(ImageRequest(TinyPng()));
  EXPECT_FALSE(first.usage.cache_hit);
  ChatResponse second = model->Complete(ImageRequest(TinyPng()));
  EXPECT_TRUE(second.usage.cache_hit);
  EXPECT_EQ(server.Count(), 1u);
  EXPECT_EQ(second.text, first.text);
  ASSERT_TRUE(second.json.has_value());
  EXPECT_EQ((*second.json)["answer"], "yes");
  EXPECT_EQ(second.usage.input_tokens, 123);
  EXPECT_EQ(second.usage.cost_usd, 0.0);

  // One readable JSON file holding the request and the answer.
  std::vector<fs::path> files{fs::directory_iterator(dir_), fs::directory_iterator()};
  ASSERT_EQ(files.size(), 1u);
  nlohmann::json stored = nlohmann::json::parse(ReadAll(files[0]));
  EXPECT_EQ(stored["request"]["model"], "openai:test-model");
  EXPECT_EQ(stored["request"]["messages"][0]["content"][1]["type"], "image");
  EXPECT_EQ(stored["response"]["finish_reason"], "stop");
}

TEST_F(CacheTest, TheKeyCoversImageBytesAndParameters) {
  ChatRequest a = ImageRequest(TinyPng());
  std::string other_png = TinyPng();
  other_png[other_png.size() - 20] ^= 1;
  ChatRequest b = ImageRequest(other_png);
  ChatRequest c = a;
  c.seed = 99;
  ChatRequest d = a;
  d.deadline_s = 3.0;  // Not part of what decides the answer.
  d.tag = "other";
  EXPECT_NE(RequestKey("openai:m", a), RequestKey("openai:m", b));
  EXPECT_NE(RequestKey("openai:m", a), RequestKey("openai:m", c));
  EXPECT_NE(RequestKey("openai:m", a), RequestKey("anthropic:m", a));
  EXPECT_EQ(RequestKey("openai:m", a), RequestKey("openai:m", d));
}

TEST_F(CacheTest, ReplayAnswersFromTheCacheWithoutTheNetwork) {
  {
    FakeServer server;
    server.Enqueue({200, OpenAiAnswer(R"({"answer":"no","confidence":0.2})")});
    auto recorder = MakeChatModel(OpenAiSpec(server), Options(CacheMode::kReadWrite));
    recorder->Complete(ImageRequest(TinyPng()));
  }
  // The server is gone and no key is set: replay still answers.
  unsetenv(kTestKeyEnv);
  auto replayer =
      MakeChatModel("openai:test-model@http://127.0.0.1:9/v1?key_env=REPLAN_TEST_LLM_KEY",
                    Options(CacheMode::kReplay));
  ChatResponse response = replayer->Complete(ImageRequest(TinyPng()));
  EXPECT_TRUE(response.usage.cache_hit);
  EXPECT_EQ((*response.json)["answer"], "no");
}

TEST_F(CacheTest, AReplayMissFailsNamingTheRequest) {
  FakeServer server;
  auto model = MakeChatModel(OpenAiSpec(server), Options(CacheMode::kReplay));
  ChatRequest request = ImageRequest(TinyPng());
  try {
    model->Complete(request);
    FAIL() << "no error";
  } catch (const ChatError& e) {
    std::string what = e.what();
    EXPECT_EQ(e.kind(), ChatErrorKind::kReplayMiss);
    EXPECT_NE(what.find("[perceiver]"), std::string::npos) << what;
    EXPECT_NE(what.find(RequestKey("openai:test-model", request).substr(0, 16)), std::string::npos)
        << what;
    EXPECT_NE(what.find("Is the lemon inside the bowl?"), std::string::npos) << what;
    EXPECT_NE(what.find("--cache read-write"), std::string::npos) << what;
  }
  EXPECT_EQ(server.Count(), 0u);
}

TEST_F(CacheTest, TheKeyAppearsInNoFileLogOrErrorTheClientWrites) {
  // Capture every log line at the most verbose level.
  std::ostringstream log;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(log);
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink));
  spdlog::set_level(spdlog::level::trace);

  FakeServer server;
  // The server echoes the key back in errors and answers, as some gateways do.
  std::string echo = std::string("Incorrect API key provided: ") + kTestKey;
  server.Enqueue({500, OpenAiError(echo, "server_error", "")});
  server.Enqueue({400, OpenAiError(echo, "invalid_request_error", "")});
  server.Enqueue({200, OpenAiAnswer(R"({"answer":"yes","confidence":1})")});
  server.Enqueue({401, OpenAiError(echo, "invalid_request_error", "invalid_api_key")});

  ChatModelOptions options = Options(CacheMode::kReadWrite);
  fs::create_directories(dir_);
  std::ofstream trace(dir_ / "attempts.jsonl");
  std::mutex trace_mutex;
  options.observer = [&](const AttemptRecord& r) {
    std::lock_guard<std::mutex> lock(trace_mutex);
    trace << nlohmann::json{{"model", r.model},     {"attempt", r.attempt}, {"status", r.status},
                            {"outcome", r.outcome}, {"error", r.error},     {"wait_s", r.wait_s}}
                 .dump()
          << "\n";
  };
  auto model = MakeChatModel(OpenAiSpec(server), options);
  ChatResponse ok = model->Complete(ImageRequest(TinyPng()));
  EXPECT_TRUE(ok.Ok());
  std::string error_text;
  try {
    model->Complete(ImageRequest(TinyPng() + "x"));
  } catch (const ChatError& e) {
    error_text = e.what();
  }
  trace.close();
  spdlog::set_default_logger(previous);

  EXPECT_FALSE(error_text.empty());
  EXPECT_EQ(error_text.find(kTestKey), std::string::npos) << error_text;
  EXPECT_EQ(log.str().find(kTestKey), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("retrying"), std::string::npos);  // The log did see the attempts.
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
    if (!entry.is_regular_file()) continue;
    ++files;
    std::string content = ReadAll(entry.path());
    EXPECT_EQ(content.find(kTestKey), std::string::npos) << entry.path();
    EXPECT_EQ(content.find("SECRET"), std::string::npos) << entry.path();
    EXPECT_EQ(content.find("uthorization"), std::string::npos) << entry.path();
  }
  EXPECT_EQ(files, 2);  // The cache file and the attempt trace.
}

}  // namespace
}  // namespace replan
