// Files written whole: what a reader finds, and the error when a file cannot be written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "replan/common/files.h"

namespace replan {
namespace {
namespace fs = std::filesystem;

std::string Read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Files, WriteFileWholeReplacesTheFileAndLeavesNoTemporaryBehind) {
  const fs::path dir = fs::temp_directory_path() / "replan_files_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "script.sh";
  WriteFileWhole(file, "first\n");
  WriteFileWhole(file, std::string("second\0with a NUL\n", 18), 0755);
  EXPECT_EQ(Read(file), std::string("second\0with a NUL\n", 18));
  struct stat st {};
  ASSERT_EQ(stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0755u);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(entries, 1);  // only the file itself
  fs::remove_all(dir);
}

TEST(Files, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
  const fs::path file = fs::temp_directory_path() / "replan_no_such_folder" / "config.json";
  fs::remove_all(file.parent_path());
  try {
    WriteFileWhole(file, "{}\n");
    FAIL() << "wrote into a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("replan_no_such_folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace replan
