// Text that leaves the program is valid: names quoted in errors have their control characters
// and invalid UTF-8 escaped (one line, no NUL), and JSON output replaces invalid UTF-8.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "replan/bench/task.h"
#include "replan/common/error.h"
#include "replan/common/jsonl.h"
#include "replan/common/strings.h"

namespace replan {
namespace {
namespace fs = std::filesystem;

TEST(Printable, EscapesControlCharactersAndInvalidUtf8) {
  EXPECT_EQ(Printable("red_cube"), "red_cube");
  EXPECT_EQ(Printable("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(Printable(std::string("nul\0here", 8)), "nul\\x00here");
  EXPECT_EQ(Printable("bad\xff\xfe"), "bad\\xff\\xfe");
  EXPECT_EQ(Printable("caf\xc3\xa9 \xe2\x82\xac"), "caf\xc3\xa9 \xe2\x82\xac");  // café €
  EXPECT_EQ(Printable("\xc3"), "\\xc3");                                       // cut short
  EXPECT_EQ(Printable("\xc0\xaf"), "\\xc0\\xaf");                              // overlong '/'
  EXPECT_EQ(Printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");                     // a surrogate
  EXPECT_TRUE(IsValidUtf8(Printable("x\xff\n")));
}

TEST(ValidUtf8, KeepsLineBreaksAndReplacesWhatIsNotUtf8) {
  EXPECT_EQ(ValidUtf8("line 1\n\tline 2"), "line 1\n\tline 2");
  EXPECT_EQ(ValidUtf8("a\xff" "b"), "a\xEF\xBF\xBD" "b");
  EXPECT_EQ(ValidUtf8("bell\a"), "bell\\x07");
  EXPECT_EQ(ValidUtf8("caf\xc3\xa9"), "caf\xc3\xa9");
}

TEST(DumpJson, ReplacesInvalidUtf8) {
  const nlohmann::json j = {{"name", "a\xff" "b"}};
  EXPECT_EQ(DumpJson(j), "{\"name\":\"a\xEF\xBF\xBD" "b\"}");
}

std::string LoadErrorOf(const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("replan_text_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "names.yaml";
  std::ofstream(file) << text;
  std::string message = "(no error)";
  try {
    LoadTask(file.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  fs::remove_all(dir);
  return message;
}

const char* kTask =
    "id: x\nscene: cabinet\ninstruction: Open it.\ntime_budget_s: 60\nsuccess: true\n";

TEST(ErrorNames, ANewlineOrNulInANameStaysOnOneEscapedLine) {
  const std::string message = LoadErrorOf(
      std::string(kTask) + "randomisation:\n  objects:\n    \"yel\\nlow\\0\": {dx: [0, 0.01]}\n");
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.find('\0'), std::string::npos) << message;
  EXPECT_NE(message.find("unknown object 'yel\\nlow\\x00'"), std::string::npos) << message;
}

TEST(ErrorNames, InvalidUtf8InANameIsEscaped) {
  const std::string message =
      LoadErrorOf(std::string(kTask) + "initial:\n  joints:\n    door\xff\xfe: 0.1\n");
  EXPECT_TRUE(IsValidUtf8(message)) << message;
  EXPECT_NE(message.find("unknown articulation 'door\\xff\\xfe'"), std::string::npos) << message;
}

TEST(ErrorNames, AnUnknownKeyWithANewlineIsEscaped) {
  const std::string message = LoadErrorOf(std::string(kTask) + "\"sett\\nle\": 1\n");
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key 'sett\\nle'"), std::string::npos) << message;
}

}  // namespace
}  // namespace replan
