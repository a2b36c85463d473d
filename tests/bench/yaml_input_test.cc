// YAML that yaml-cpp reads but that is not what the author meant: nesting beyond the parser's
// depth limit and duplicate keys are errors naming the file, the line and what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "replan/bench/task.h"
#include "replan/common/error.h"

namespace replan {
namespace {
namespace fs = std::filesystem;

std::string LoadErrorOf(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("replan_yaml_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / name;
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

const char* kTask = "id: x\nscene: cabinet\ninstruction: Open it.\ntime_budget_s: 60\n";

TEST(YamlInput, NestingBeyondTheParsersLimitSaysSo) {
  const std::string message = LoadErrorOf(
      "nested.yaml",
      std::string(kTask) + "success: true\ninitial: " + std::string(600, '[') +
          std::string(600, ']') + "\n");
  EXPECT_NE(message.find("nested.yaml:6: "), std::string::npos) << message;
  EXPECT_NE(message.find("lists and maps nest too deeply"), std::string::npos) << message;
  EXPECT_EQ(message.find("bad file"), std::string::npos) << message;
}

TEST(YamlInput, ADuplicateKeyIsAnError) {
  const std::string message =
      LoadErrorOf("dup.yaml", std::string(kTask) + "success: true\nsuccess: false\n");
  EXPECT_NE(message.find("dup.yaml:6: duplicate key 'success' (first on line 5)"),
            std::string::npos)
      << message;
}

TEST(YamlInput, ADuplicateKeyInANestedMapIsAnError) {
  const std::string message = LoadErrorOf(
      "nested_dup.yaml", std::string(kTask) +
                             "success: true\ninitial:\n  joints:\n"
                             "    wooden_cabinet_right_door: 0.1\n"
                             "    wooden_cabinet_right_door: 0.2\n");
  EXPECT_NE(message.find("nested_dup.yaml:9: duplicate key 'wooden_cabinet_right_door' (first "
                         "on line 8)"),
            std::string::npos)
      << message;
}

// Nested aliases: a0 is ten items, each further level ten uses of the one before, so a8 stands
// for 10^9 items in a few hundred bytes. `inline_list` writes them as the items of one list.
std::string NestedAnchors(bool inline_list) {
  std::string text = inline_list ? "[&a0 [x, x, x, x, x, x, x, x, x, x]" : "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 8; ++i) {
    std::string level = "&a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) level += (j ? ", *a" : "*a") + std::to_string(i - 1);
    level += "]";
    text += inline_list ? ", " + level : "a" + std::to_string(i) + ": " + level + "\n";
  }
  return inline_list ? text + "]" : text;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Walking every use of an alias took exponential time: the duplicate-key check of these lines
// did not end (found by fuzzing the task and catalogue loaders).
TEST(YamlInput, NestedAliasesAreReadInLinearTime) {
  const auto start = std::chrono::steady_clock::now();
  const std::string message =
      LoadErrorOf("aliases.yaml", NestedAnchors(false) + kTask + "success: true\n");
  EXPECT_NE(message.find("aliases.yaml:1: unknown key 'a0'"), std::string::npos) << message;
  EXPECT_LT(SecondsSince(start), 30) << message;
}

// A number given as an alias of such a list was printed whole in the error (10^9 items). The
// error is at the line of the anchored list: an alias is that node itself.
TEST(YamlInput, ANumberGivenAsAnAliasedListIsNamedNotPrinted) {
  const auto start = std::chrono::steady_clock::now();
  const std::string message = LoadErrorOf(
      "alias_number.yaml", "id: x\nscene: cabinet\ninstruction: Open it.\nsuccess: true\n"
                           "settle_s: " + NestedAnchors(true) + "\ntime_budget_s: *a8\n");
  EXPECT_NE(message.find("alias_number.yaml:5: time_budget_s: must be a number, not a list"),
            std::string::npos)
      << message;
  EXPECT_LT(SecondsSince(start), 30) << message;
}

}  // namespace
}  // namespace replan
