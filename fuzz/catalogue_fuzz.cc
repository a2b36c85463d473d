// Fuzzes the scene catalogue loader: the text as a scene's catalogue.yaml, beside the models of
// the source tree's scenes (a scratch copy of scenes/ made of links), so `model: scene.xml` and
// the robot the models include resolve. MuJoCo compiles the named model for every input, which
// makes this the slowest target.
#include <string>

#include "fuzz_common.h"
#include "replan/control/cost.h"
#include "replan/sim/scene_loader.h"

namespace {
namespace fs = std::filesystem;

// scenes/ mirrored under the scratch folder: a folder per scene package with links to its files.
const fs::path& SceneMirror() {
  static const fs::path mirror = [] {
    const fs::path root = replan::fuzz::ScratchDir() / "scenes";
    for (const auto& dir : fs::directory_iterator(fs::path(REPLAN_SOURCE_DIR) / "scenes")) {
      if (!dir.is_directory()) continue;
      fs::create_directories(root / dir.path().filename());
      for (const auto& file : fs::directory_iterator(dir.path())) {
        if (file.path().filename() == "catalogue.yaml") continue;
        fs::create_symlink(file.path(), root / dir.path().filename() / file.path().filename());
      }
    }
    return root;
  }();
  return mirror;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace replan;
  static const auto& scenes = fuzz::Scenes();  // installs MuJoCo's error handlers
  static const fs::path& mirror = SceneMirror();
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The package folder the catalogue's `scene:` names, else the cabinet's.
  std::string package = fuzz::TopLevelValue(text, "scene");
  if (!scenes.count(package) || !fs::is_directory(mirror / package)) package = "cabinet";
  const fs::path file = mirror / package / "catalogue.yaml";
  fuzz::WriteFile(file, text);
  fuzz::ExpectOnlyInputErrors("catalogue", [&] {
    std::unique_ptr<Scene> scene = LoadSceneCatalogue(file);
    (void)NamesOf(*scene);
  });
  return 0;
}
