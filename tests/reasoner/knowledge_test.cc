// The reasoner's knowledge is general: many household categories, and no benchmark task, scene
// instance or seed in its data or in the source.
#include "replan/reasoner/knowledge.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "replan/common/error.h"
#include "reasoner_fixture.h"

namespace replan::reasoner {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(KnowledgeBase, KnowsManyHouseholdCategoriesAndTheirAffordances) {
  const KnowledgeBase& kb = testing::Kb();
  EXPECT_GE(kb.categories.size(), 50u);
  for (const char* c : {"drawer", "fridge", "oven", "box", "bowl", "plate", "mug", "bottle", "jar",
                        "apple", "lemon", "switch", "button", "knob"}) {
    EXPECT_TRUE(kb.FindCategory(c)) << c;
  }
  EXPECT_TRUE(kb.Affords("fridge", "container"));
  EXPECT_TRUE(kb.Affords("lever", "actuator"));
  EXPECT_TRUE(kb.Affords("scale", "pressure_sensor"));
  EXPECT_EQ(kb.CategoryOf("cupboard"), "cabinet");
  EXPECT_EQ(kb.CategoryOf("cubes"), "cube");
  EXPECT_FALSE(kb.operators.empty());
  EXPECT_FALSE(kb.hypotheses.empty());
}

TEST(KnowledgeBase, ABrokenDataFileIsAnErrorNamingIt) {
  const fs::path dir = fs::temp_directory_path() / "replan_bad_knowledge";
  fs::create_directories(dir);
  for (const char* f : {"categories.yaml", "language.yaml", "operators.yaml", "failures.yaml"}) {
    fs::copy_file(KnowledgeBase::DefaultDir() / f, dir / f, fs::copy_options::overwrite_existing);
  }
  std::ofstream(dir / "operators.yaml") << "operators:\n  - name: open\n    params: [[a, doorway]]\n"
                                           "    subtask: open {a}\n    program: x\n";
  try {
    KnowledgeBase::Load(dir);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("operators.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("doorway"), std::string::npos) << m;
  }
  fs::remove(dir / "failures.yaml");
  EXPECT_THROW(KnowledgeBase::Load(dir), InputError);
  fs::remove_all(dir);
}

// The scene instance names that are not also plain words of a category (a "crate" named crate
// is a word; "red_block" is one scene's object).
std::set<std::string> InstanceNames() {
  std::set<std::string> names;
  const KnowledgeBase& kb = testing::Kb();
  for (const auto& entry : fs::directory_iterator(fs::path(REPLAN_SOURCE_DIR) / "scenes")) {
    const fs::path catalogue = entry.path() / "catalogue.yaml";
    if (!fs::exists(catalogue)) continue;
    for (const auto& o : YAML::LoadFile(catalogue.string())["objects"]) {
      const std::string name = o["name"].as<std::string>();
      if (kb.CategoryOf(name).empty()) names.insert(name);
    }
  }
  return names;
}

TEST(KnowledgeBase, NoSourceFileOrDataFileNamesABenchmarkTaskOrSceneObject) {
  const std::set<std::string> names = InstanceNames();
  ASSERT_GE(names.size(), 8u);
  // "t3" as a file names it, "T3" as prose does.
  const std::regex task_id(R"(\b[tT][1-8]\b)");
  const fs::path src = fs::path(REPLAN_SOURCE_DIR) / "src/replan";
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    if (!entry.is_regular_file()) continue;
    const std::string text = Read(entry.path());
    const std::string rel = fs::relative(entry.path(), src).string();
    for (const auto& name : names) {
      EXPECT_EQ(std::regex_search(text, std::regex("\\b" + name + "\\b")), false)
          << rel << " names the scene object " << name;
    }
    EXPECT_FALSE(std::regex_search(text, task_id)) << rel << " names a benchmark task";
  }
}

}  // namespace
}  // namespace replan::reasoner
