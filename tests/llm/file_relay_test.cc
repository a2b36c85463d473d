// The file relay: requests written whole to a folder with their images, answers read back from
// files a scripted answerer writes, a bounded wait, and answers parsed against the schema.
#include "replan/llm/file_relay.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "replan/llm/factory.h"

namespace replan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("replan_relay_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string Read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Waits for req-N.json, calls `answer` with it and writes ans-N.txt under a temporary name
// first, as an answerer should.
std::thread Answerer(const fs::path& dir, int n, std::function<std::string(const json&)> answer) {
  return std::thread([=] {
    const fs::path req = dir / ("req-" + std::to_string(n) + ".json");
    for (int i = 0; i < 1000 && !fs::exists(req); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const json request = json::parse(Read(req));
    // One temporary name per answerer: answerers running side by side must not share it.
    const fs::path tmp = dir / ("answer-" + std::to_string(n) + ".partial");
    std::ofstream(tmp) << answer(request);
    fs::rename(tmp, dir / request["answer_file"].get<std::string>());
  });
}

TEST(FileRelay, WritesTheRequestWithItsImagesAndReadsTheAnswer) {
  const fs::path dir = FreshDir("basic");
  auto model = MakeChatModel("files:" + dir.string() + "?timeout_s=20");
  ChatRequest request;
  request.system = "You plan for a robot.";
  request.tag = "perceiver";
  request.messages = {ChatMessage::UserWithImage("What is on the shelf?", std::string("\x89PNG fake", 9))};
  request.json_schema = JsonSchema{"answer", {{"type", "object"},
                                              {"properties", {{"answer", {{"type", "string"}}}}},
                                              {"required", {"answer"}}}};
  json seen;
  auto answerer = Answerer(dir, 1, [&](const json& r) {
    seen = r;
    return "I see a mug.\n```json\n{\"answer\": \"a blue mug\"}\n```\n";
  });
  const ChatResponse response = model->Complete(request);
  answerer.join();
  EXPECT_TRUE(response.Ok()) << response.json_error;
  ASSERT_TRUE(response.json.has_value());
  EXPECT_EQ((*response.json)["answer"], "a blue mug");
  EXPECT_EQ(seen["system"], "You plan for a robot.");
  EXPECT_EQ(seen["tag"], "perceiver");
  EXPECT_EQ(seen["messages"][0]["content"][0]["text"], "What is on the shelf?");
  const std::string image = seen["messages"][0]["content"][1]["file"];
  EXPECT_EQ(Read(dir / image), std::string("\x89PNG fake", 9));
  EXPECT_TRUE(seen.contains("json_schema"));
  const std::string readable = Read(dir / "req-1.md");
  EXPECT_NE(readable.find("What is on the shelf?"), std::string::npos);
  EXPECT_NE(readable.find("[image: " + image + "]"), std::string::npos);
  EXPECT_NE(readable.find("ans-1.txt"), std::string::npos);
}

TEST(FileRelay, AnAnswerThatBreaksTheSchemaIsReportedNotThrown) {
  const fs::path dir = FreshDir("schema");
  FileRelayChatModel model(dir, 20);
  ChatRequest request;
  request.messages = {ChatMessage::User("Answer in JSON")};
  request.json_schema = JsonSchema{"answer", {{"type", "object"}, {"required", {"answer"}}}};
  auto answerer = Answerer(dir, 1, [](const json&) { return "no JSON here"; });
  const ChatResponse response = model.Complete(request);
  answerer.join();
  EXPECT_FALSE(response.Ok());
  EXPECT_NE(response.json_error.find("no JSON"), std::string::npos) << response.json_error;
}

TEST(FileRelay, NumbersContinuePastRequestsAlreadyInTheFolder) {
  const fs::path dir = FreshDir("numbers");
  fs::create_directories(dir);
  std::ofstream(dir / "req-7.json") << "{}";
  FileRelayChatModel model(dir, 20);
  auto answerer = Answerer(dir, 8, [](const json&) { return "ok"; });
  EXPECT_EQ(model.Complete({.messages = {ChatMessage::User("hello")}}).text, "ok");
  answerer.join();
}

TEST(FileRelay, ConcurrentRequestsGetTheirOwnAnswers) {
  const fs::path dir = FreshDir("concurrent");
  FileRelayChatModel model(dir, 20);
  std::vector<ChatRequest> requests;
  for (int i = 0; i < 4; ++i) requests.push_back({.messages = {ChatMessage::User("question " + std::to_string(i))}});
  std::vector<std::thread> answerers;
  for (int n = 1; n <= 4; ++n) {
    answerers.push_back(Answerer(dir, n, [](const json& r) {
      return "answer to " + r["messages"][0]["content"][0]["text"].get<std::string>();
    }));
  }
  const auto outcomes = CompleteAll(model, requests, 4);
  for (auto& a : answerers) a.join();
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(outcomes[i].response.has_value());
    EXPECT_EQ(outcomes[i].response->text, "answer to question " + std::to_string(i));
  }
}

TEST(FileRelay, NoAnswerInTimeIsATimeoutAndAStopEndsTheWait) {
  const fs::path dir = FreshDir("timeout");
  FileRelayChatModel slow(dir, 0.6);
  const auto start = std::chrono::steady_clock::now();
  try {
    slow.Complete({.messages = {ChatMessage::User("anyone?")}});
    FAIL() << "no answer was written, yet the call returned";
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kTimeout);
    EXPECT_NE(std::string(e.what()).find("ans-1.txt"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);

  std::atomic<bool> stop{false};
  FileRelayChatModel stoppable(dir, 600, &stop);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = true;
  });
  EXPECT_THROW(stoppable.Complete({.messages = {ChatMessage::User("anyone?")}}), ChatError);
  stopper.join();
}

TEST(FileRelay, BadSpecsSayWhatIsAccepted) {
  EXPECT_THROW(MakeChatModel("files:"), ChatError);
  try {
    MakeChatModel("files:/tmp/replan_relay_spec?wait=3");
    FAIL();
  } catch (const ChatError& e) {
    EXPECT_EQ(e.kind(), ChatErrorKind::kConfig);
    EXPECT_NE(std::string(e.what()).find("timeout_s"), std::string::npos);
  }
}

TEST(TerminalModel, PrintsTheRequestAndReadsTheAnswerUpToADotLine) {
  const fs::path dir = FreshDir("terminal");
  std::istringstream in("{\"answer\":\n \"a drawer\"}\n.\nthe next answer\n");
  std::ostringstream out;
  TerminalChatModel model(dir, in, out);
  ChatRequest request;
  request.messages = {ChatMessage::UserWithImage("What is open?", "PNGDATA")};
  request.json_schema = JsonSchema{"answer", {{"type", "object"}, {"required", {"answer"}}}};
  const ChatResponse first = model.Complete(request);
  ASSERT_TRUE(first.json.has_value()) << first.json_error;
  EXPECT_EQ((*first.json)["answer"], "a drawer");
  EXPECT_NE(out.str().find("What is open?"), std::string::npos);
  EXPECT_NE(out.str().find((dir / "req-1-img-1.png").string()), std::string::npos) << out.str();
  EXPECT_EQ(Read(dir / "req-1-img-1.png"), "PNGDATA");
  EXPECT_EQ(model.Complete({.messages = {ChatMessage::User("next?")}}).text, "the next answer\n");
  EXPECT_THROW(model.Complete({.messages = {ChatMessage::User("and?")}}), ChatError) << "the input has ended";
}

}  // namespace
}  // namespace replan
