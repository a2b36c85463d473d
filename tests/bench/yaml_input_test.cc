// YAML that yaml-cpp reads but that is not what the author meant: nesting beyond the parser's
// depth limit and duplicate keys are errors naming the file, the line and what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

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

}  // namespace
}  // namespace replan
