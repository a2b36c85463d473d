// The replan executable against model servers that misbehave: a key a server echoes reaches
// neither the terminal nor the cache, and a run whose model cannot be reached ends with its own
// exit code and says why.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../llm/fake_server.h"
#include "../llm/raw_server.h"
#include "run_replan.h"

namespace {
namespace fs = std::filesystem;

using replan::testing::FakeServer;
using replan::testing::Received;
using replan::testing::Reply;
using replan::testing::RunReplan;

constexpr char kKey[] = "sk-cli-echo-0123456789-SECRET-klmnop";

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(CliModel, ChatNeverPrintsOrCachesAKeyTheServerEchoes) {
  FakeServer server;
  server.SetHandler([](const Received& r) {
    const std::string key = r.headers.at("authorization").substr(7);
    nlohmann::json body = nlohmann::json::parse(replan::testing::OpenAiAnswer("echo: " + key));
    body["model"] = key;
    return Reply{200, body.dump(), {{"x-request-id", key}}};
  });
  const fs::path cache = fs::temp_directory_path() / ("replan_cli_echo_" + std::to_string(getpid()));
  fs::remove_all(cache);
  setenv("REPLAN_CLI_ECHO_KEY", kKey, 1);
  const auto r = RunReplan("chat --llm 'openai:m@" + server.Url() +
                           "/v1?key_env=REPLAN_CLI_ECHO_KEY' --cache read-write --cache-dir " +
                           cache.string() + " hello");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("echo: [redacted]"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(kKey), std::string::npos) << r.output;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(cache)) {
    ++files;
    EXPECT_EQ(ReadAll(entry.path()).find(kKey), std::string::npos) << entry.path();
  }
  EXPECT_EQ(files, 1);
  fs::remove_all(cache);
}

TEST(CliModel, ARunWhoseModelCannotBeReachedExitsWithFourAndTheLastError) {
  std::string url;
  {
    replan::testing::RawServer gone([](replan::testing::RawConnection&) {});
    url = gone.Url();  // a port nothing listens on once the server is gone
  }
  const fs::path out = fs::temp_directory_path() / ("replan_cli_unreachable_" + std::to_string(getpid()));
  fs::remove_all(out);
  const auto r = RunReplan("run --task " REPLAN_SOURCE_DIR "/tasks/rc/t1.yaml --no-video "
                           "--image-width 160 --image-height 120 --llm 'openai:m@" + url +
                           "/v1?retries=1' --out " + out.string());
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("stopped: model unreachable (last error:"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("could not reach " + url), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("model attempt 1"), std::string::npos) << r.output;  // shown as it fails
  const std::string trace = ReadAll(out / "trace.jsonl");
  EXPECT_NE(trace.find(R"("event":"model_unreachable")"), std::string::npos);
  EXPECT_NE(trace.find(R"("stop_reason":"model unreachable")"), std::string::npos);
  EXPECT_NE(trace.find(R"("model_error":)"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
