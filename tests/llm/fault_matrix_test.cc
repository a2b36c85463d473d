// The model client against servers that misbehave in every way met in practice: each must end
// within its bound with a ChatError whose kind and message say what happened (or, for a server
// that echoes the key, with an answer that no longer holds it). The test prints the table
// mode -> outcome, time, message that docs/models.md shows under "Faults".
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "raw_server.h"
#include "test_util.h"

namespace replan {
namespace {

using namespace replan::testing;

// Short bounds so that the whole matrix stays within seconds: 1 s per attempt, one retry, a
// 2.5 s deadline per call, answers up to 1 MB.
ChatModelOptions MatrixOptions() {
  ChatModelOptions options = FastOptions();
  options.timeout_s = 1.0;
  options.connect_timeout_s = 1.0;
  options.deadline_s = 2.5;
  options.max_answer_bytes = 1 << 20;
  options.retry.max_retries = 1;
  return options;
}

// The spec of an OpenAI-compatible server at `url` that is sent the test key.
std::string SpecAt(const std::string& url) {
  setenv(kTestKeyEnv, kTestKey, 1);
  return "openai:test-model@" + url + "/v1?key_env=" + kTestKeyEnv;
}

std::string HttpHead(int status, const std::string& reason, const std::string& extra) {
  return "HTTP/1.1 " + std::to_string(status) + " " + reason +
         "\r\nContent-Type: application/json\r\nConnection: close\r\n" + extra + "\r\n";
}

// One row of the matrix.
struct Row {
  std::string mode;
  std::string outcome;  // the ChatError kind, or "answer" when the call returned
  double seconds = 0;
  std::string message;
};

// Calls the model once and fills the row; `model` is built for the server under test.
Row Call(const std::string& mode, ChatModel& model, const ChatRequest& request) {
  Row row{mode, "", 0, ""};
  const auto start = std::chrono::steady_clock::now();
  try {
    ChatResponse response = model.Complete(request);
    row.outcome = "answer";
    row.message = response.text;
  } catch (const ChatError& e) {
    row.outcome = ChatErrorKindName(e.kind());
    row.message = e.what();
  }
  row.seconds = Since(start);
  return row;
}

ChatRequest Hello() {
  ChatRequest request;
  request.messages = {ChatMessage::User("hello")};
  request.tag = "matrix";
  return request;
}

std::string Quote(std::string text, size_t max = 150) {
  for (char& c : text) {
    if (c == '\n' || c == '|') c = ' ';
  }
  return text.size() <= max ? text : text.substr(0, max - 3) + "...";
}

std::string FileText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Expected {
  const char* kind;
  double bound_s;
  const char* says;  // a phrase the message must hold
};

TEST(FaultMatrix, EveryMisbehavingServerEndsWithinItsBoundWithAClearError) {
  std::vector<Row> rows;
  std::vector<Expected> expected;
  auto check = [&](Row row, Expected want) {
    EXPECT_EQ(row.outcome, want.kind) << row.mode << ": " << row.message;
    EXPECT_LT(row.seconds, want.bound_s) << row.mode << ": " << row.message;
    EXPECT_NE(row.message.find(want.says), std::string::npos) << row.mode << ": " << row.message;
    EXPECT_EQ(row.message.find(kTestKey), std::string::npos) << row.mode << ": " << row.message;
    rows.push_back(std::move(row));
    expected.push_back(want);
  };
  const std::string answer = OpenAiAnswer("hi");

  {  // Accepts, reads the request, never answers.
    RawServer server([](RawConnection& c) {
      if (c.ReadRequest()) c.Hold();
    });
    auto model = MakeChatModel(SpecAt(server.Url()), MatrixOptions());
    check(Call("silent server", *model, Hello()), {"timeout", 3.0, "no answer within 1.0 s"});
  }
  {  // An endless body (a 50 MB answer and more), sent as fast as the client reads it.
    RawServer server([](RawConnection& c) {
      if (!c.ReadRequest()) return;
      if (!c.Send(HttpHead(200, "OK", "Transfer-Encoding: chunked\r\n"))) return;
      const std::string chunk(65536, 'x');
      std::ostringstream framed;
      framed << std::hex << chunk.size() << "\r\n" << chunk << "\r\n";
      for (int i = 0; i < 800 && c.Send(framed.str()); ++i) {
      }
    });
    auto model = MakeChatModel(SpecAt(server.Url()), MatrixOptions());
    check(Call("huge answer (endless body)", *model, Hello()),
          {"answer_too_large", 1.0, "larger than the limit of 1048576 bytes"});
  }
  {  // A huge answer announced by its Content-Length: refused before the body is read.
    FakeServer server;
    server.SetDefault({200, OpenAiAnswer(std::string(3 << 20, 'y'))});
    auto model = MakeChatModel(OpenAiSpec(server), MatrixOptions());
    check(Call("huge answer (3 MB, Content-Length)", *model, Hello()),
          {"answer_too_large", 1.0, "larger than the limit"});
  }
  {  // Echoes the key in every field it can: the answer must come back without it.
    FakeServer server;
    server.SetHandler([](const Received& r) {
      const std::string key = r.headers.at("authorization").substr(7);
      nlohmann::json body = nlohmann::json::parse(OpenAiAnswer("your key is " + key));
      body["model"] = "model-" + key;
      return Reply{200, body.dump(), {{"x-request-id", "req-" + key}}};
    });
    auto model = MakeChatModel(OpenAiSpec(server), MatrixOptions());
    Row row = Call("echoed key", *model, Hello());
    EXPECT_NE(row.message.find("your key is [redacted]"), std::string::npos) << row.message;
    check(row, {"answer", 1.0, "[redacted]"});
  }
  {  // A 200 whose JSON stops half-way.
    FakeServer server;
    server.SetDefault({200, answer.substr(0, answer.size() / 2)});
    auto model = MakeChatModel(OpenAiSpec(server), MatrixOptions());
    check(Call("truncated JSON", *model, Hello()),
          {"malformed_response", 1.0, "the body is not JSON"});
  }
  {  // A proxy's or login page's HTML with status 200.
    FakeServer server;
    server.SetDefault({200, "<html><body><h1>Welcome to the gateway</h1></body></html>"});
    auto model = MakeChatModel(OpenAiSpec(server), MatrixOptions());
    check(Call("HTML with 200", *model, Hello()),
          {"malformed_response", 1.0, "it begins: <html>"});
  }
  {  // Reads the request, then resets the connection.
    RawServer server([](RawConnection& c) {
      if (c.ReadRequest()) c.Reset();
    });
    auto model = MakeChatModel(SpecAt(server.Url()), MatrixOptions());
    check(Call("connection reset", *model, Hello()), {"connection", 1.5, "could not reach"});
  }
  {  // Nothing listens on the port at all.
    std::string url;
    {
      RawServer gone([](RawConnection&) {});
      url = gone.Url();
    }
    auto model = MakeChatModel(SpecAt(url), MatrixOptions());
    check(Call("nothing listening", *model, Hello()), {"connection", 1.5, "could not reach"});
  }
  {  // 500 on every attempt.
    FakeServer server;
    server.SetDefault({500, OpenAiError("The server had an error", "server_error", "")});
    auto model = MakeChatModel(OpenAiSpec(server), MatrixOptions());
    check(Call("500 forever", *model, Hello()), {"server", 1.5, "after 2 attempts"});
    EXPECT_EQ(server.Count(), 2u);
  }
  {  // 429 asking for a wait of about 11 days: not trusted (over 60 s), the backoff is used.
    FakeServer server;
    server.SetDefault({429, OpenAiError("Rate limit reached", "requests", "rate_limit_exceeded"),
                       {{"retry-after", "999999"}}});
    auto model = MakeChatModel(OpenAiSpec(server), MatrixOptions());
    check(Call("429, Retry-After 999999 s", *model, Hello()),
          {"rate_limited", 1.5, "HTTP 429"});
    EXPECT_EQ(server.Count(), 2u);
  }
  {  // 429 asking for 30 s, more than the deadline leaves: fails at once rather than waiting.
    FakeServer server;
    server.SetDefault({429, OpenAiError("Rate limit reached", "requests", "rate_limit_exceeded"),
                       {{"retry-after", "30"}}});
    auto model = MakeChatModel(OpenAiSpec(server), MatrixOptions());
    check(Call("429, Retry-After 30 s", *model, Hello()),
          {"deadline", 1.0, "deadline would pass while waiting 30.00 s"});
  }
  {  // Headers and a valid start of the body, then a byte every 50 ms.
    RawServer server([&answer](RawConnection& c) {
      if (!c.ReadRequest()) return;
      if (!c.Send(HttpHead(200, "OK", "Content-Length: " + std::to_string(answer.size()) + "\r\n")))
        return;
      for (char byte : answer) {
        if (!c.Send(std::string(1, byte)) || !c.Sleep(0.05)) return;
      }
    });
    auto model = MakeChatModel(SpecAt(server.Url()), MatrixOptions());
    check(Call("drip-feed (a byte per 50 ms)", *model, Hello()),
          {"timeout", 3.0, "no answer within 1.0 s"});
  }
  {  // Headers, then silence.
    RawServer server([&answer](RawConnection& c) {
      if (!c.ReadRequest()) return;
      if (!c.Send(HttpHead(200, "OK", "Content-Length: " + std::to_string(answer.size()) + "\r\n")))
        return;
      c.Hold();
    });
    auto model = MakeChatModel(SpecAt(server.Url()), MatrixOptions());
    check(Call("headers then stall", *model, Hello()), {"timeout", 3.0, "no answer within 1.0 s"});
  }
  {  // A silent server and a stop (Ctrl-C) 0.3 s into the call.
    RawServer server([](RawConnection& c) {
      if (c.ReadRequest()) c.Hold();
    });
    std::atomic<bool> stop{false};
    ChatModelOptions options = MatrixOptions();
    options.deadline_s = 60;
    options.timeout_s = 30;
    options.stop = &stop;
    auto model = MakeChatModel(SpecAt(server.Url()), options);
    std::thread stopper([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      stop = true;
    });
    check(Call("silent server, Ctrl-C after 0.3 s", *model, Hello()),
          {"interrupted", 1.0, "stopped (interrupted)"});
    stopper.join();
  }

  std::string table =
      "| mode | outcome | time | bound | message |\n|---|---|---|---|---|\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    table += "| " + rows[i].mode + " | " + rows[i].outcome + " | " +
             std::to_string(rows[i].seconds).substr(0, 4) + " s | " +
             std::to_string(expected[i].bound_s).substr(0, 3) + " s | " + Quote(rows[i].message) +
             " |\n";
  }
  std::cout << table;
}

// A server echoing the key in a good answer: nothing written anywhere holds it.
TEST(FaultMatrix, AnEchoedKeyReachesNeitherTheAnswerNorTheCacheNorAnError) {
  FakeServer server;
  server.SetHandler([](const Received& r) {
    const std::string key = r.headers.at("authorization").substr(7);
    if (r.Json()["messages"][0]["content"] == "fail") {
      return Reply{400, OpenAiError("bad request from " + key, "invalid_request_error", "")};
    }
    // The key once verbatim and once with JSON escapes, in the text, the JSON and the refusal.
    std::string escaped = "\\u0073" + key.substr(1);
    std::string body = OpenAiAnswer("KEY1 KEY2");
    body.replace(body.find("KEY1"), 4, key);
    body.replace(body.find("KEY2"), 4, escaped);
    return Reply{200, body, {{"x-request-id", key}}};
  });
  const auto dir = std::filesystem::temp_directory_path() / "replan-echo-cache";
  std::filesystem::remove_all(dir);
  ChatModelOptions options = MatrixOptions();
  options.cache_mode = CacheMode::kReadWrite;
  options.cache_dir = dir.string();
  auto model = MakeChatModel(OpenAiSpec(server), options);
  ChatResponse response = model->Complete(Hello());
  EXPECT_EQ(response.text, "[redacted] [redacted]");
  EXPECT_EQ(response.request_id, "[redacted]");

  ChatRequest structured = SchemaRequest();
  server.SetHandler([](const Received& r) {
    const std::string key = r.headers.at("authorization").substr(7);
    return Reply{200, OpenAiAnswer(R"({"answer":")" + key + R"(","confidence":1})")};
  });
  ChatResponse json = model->Complete(structured);
  ASSERT_TRUE(json.json.has_value()) << json.json_error;
  EXPECT_EQ((*json.json)["answer"], "[redacted]");

  ChatRequest failing = Hello();
  failing.messages = {ChatMessage::User("fail")};
  server.SetHandler([](const Received& r) {
    const std::string key = r.headers.at("authorization").substr(7);
    return Reply{400, OpenAiError("bad request from " + key, "invalid_request_error", "")};
  });
  try {
    model->Complete(failing);
    ADD_FAILURE() << "a 400 must throw";
  } catch (const ChatError& e) {
    EXPECT_EQ(std::string(e.what()).find(kTestKey), std::string::npos) << e.what();
  }

  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    const std::string text = FileText(entry.path());
    EXPECT_EQ(text.find(kTestKey), std::string::npos) << entry.path();
    EXPECT_EQ(text.find(std::string(kTestKey).substr(1)), std::string::npos) << entry.path();
  }
  EXPECT_EQ(files, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace replan

namespace replan {
namespace {

using namespace replan::testing;

// The spec's own deadline_s and max_answer_bytes bound a call; a bad value is a clear error.
TEST(FaultMatrix, TheSpecSetsTheCallsDeadlineAndTheLargestAnswer) {
  RawServer silent([](RawConnection& c) {
    if (c.ReadRequest()) c.Hold();
  });
  setenv(kTestKeyEnv, kTestKey, 1);
  const std::string base = "openai:test-model@" + silent.Url() + "/v1?key_env=" + kTestKeyEnv;
  ChatModelOptions options = FastOptions();
  options.timeout_s = 30;
  auto model = MakeChatModel(base + "&deadline_s=0.6", options);
  Row row = Call("silent, deadline_s=0.6", *model, Hello());
  EXPECT_EQ(row.outcome, "deadline") << row.message;
  EXPECT_LT(row.seconds, 1.2) << row.message;
  EXPECT_NE(row.message.find("no answer before the call's deadline"), std::string::npos)
      << row.message;

  FakeServer server;
  server.SetDefault({200, OpenAiAnswer(std::string(500, 'a'))});
  auto small = MakeChatModel(OpenAiSpec(server, "&max_answer_bytes=100"), options);
  row = Call("max_answer_bytes=100", *small, Hello());
  EXPECT_EQ(row.outcome, "answer_too_large") << row.message;
  EXPECT_NE(row.message.find("larger than the limit of 100 bytes"), std::string::npos)
      << row.message;

  try {
    MakeChatModel(OpenAiSpec(server, "&max_answer_bytes=lots"), options);
    ADD_FAILURE() << "max_answer_bytes=lots must be refused";
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kConfig);
    EXPECT_NE(std::string(e.what()).find("max_answer_bytes=lots is not a non-negative number"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace replan

namespace replan {
namespace {

using namespace replan::testing;

// A cache file that holds a key (written by hand, or before answers were cleaned) is cleaned
// when it is read back, in replay mode too, where no key is read to send.
TEST(FaultMatrix, AKeyInACacheFileIsCleanedWhenTheAnswerIsReplayed) {
  const auto dir = std::filesystem::temp_directory_path() / "replan-replay-key-cache";
  std::filesystem::remove_all(dir);
  setenv(kTestKeyEnv, kTestKey, 1);
  const std::string spec =
      std::string("openai:test-model@http://127.0.0.1:9/v1?key_env=") + kTestKeyEnv;
  ResponseCache cache(dir.string());
  ChatResponse stored;
  stored.text = std::string("the key is ") + kTestKey;
  cache.Store(RequestKey("openai:test-model", Hello()), DescribeRequest("openai:test-model", Hello()),
              stored);
  ChatModelOptions options;
  options.cache_mode = CacheMode::kReplay;
  options.cache_dir = dir.string();
  auto model = MakeChatModel(spec, options);
  ChatResponse replayed = model->Complete(Hello());
  EXPECT_TRUE(replayed.usage.cache_hit);
  EXPECT_EQ(replayed.text, "the key is [redacted]");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace replan
