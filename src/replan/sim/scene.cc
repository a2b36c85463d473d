#include "replan/sim/scene.h"
#include "replan/common/search_path.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "replan/common/error.h"
#include "replan/common/strings.h"
#include "replan/sim/scene_loader.h"

namespace replan {
namespace fs = std::filesystem;

namespace {

constexpr char kCatalogueFile[] = "catalogue.yaml";

// Folders searched for bare scene names: $REPLAN_SCENES (colon-separated), then the source tree.
// A bare name not found there may still name a package folder in the working directory.
std::vector<fs::path> SceneDirs() { return SearchPath("REPLAN_SCENES", "scenes"); }

// The catalogue file a name or path stands for.
fs::path ResolveCatalogue(const std::string& name_or_path) {
  const fs::path given(name_or_path);
  const bool bare = name_or_path.find('/') == std::string::npos && given.extension() != ".yaml" &&
                    given.extension() != ".yml" && name_or_path != "." && name_or_path != "..";
  std::error_code ec;
  if (!bare) {
    if (fs::is_directory(given, ec)) {
      fs::path file = given / kCatalogueFile;
      if (!fs::is_regular_file(file, ec)) {
        throw InputError(fmt::format("{}: scene folder has no {}", name_or_path, kCatalogueFile));
      }
      return file;
    }
    if (fs::is_regular_file(given, ec)) return given;
    throw InputError(fmt::format("{}: no such scene folder or catalogue file", name_or_path));
  }
  std::vector<fs::path> dirs = SceneDirs();
  std::vector<std::string> available, searched;
  for (const fs::path& dir : dirs) {
    fs::path file = dir / name_or_path / kCatalogueFile;
    if (fs::is_regular_file(file, ec)) return file;
    searched.push_back(dir.string());
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (fs::is_regular_file(entry.path() / kCatalogueFile, ec)) {
        available.push_back(entry.path().filename().string());
      }
    }
  }
  // A folder of that name in the working directory is a package too.
  if (fs::path file = given / kCatalogueFile; fs::is_regular_file(file, ec)) return file;
  std::sort(available.begin(), available.end());
  available.erase(std::unique(available.begin(), available.end()), available.end());
  throw InputError(fmt::format("scene '{}' not found in {}; closest scenes: {}",
                               Printable(name_or_path),
                               JoinNames(searched),
                               JoinNames(ClosestNames(name_or_path, available))));
}

}  // namespace

std::vector<std::string> Scene::PackageNames() {
  std::vector<std::string> names;
  for (const fs::path& dir : SceneDirs()) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (fs::is_regular_file(entry.path() / kCatalogueFile, ec)) {
        names.push_back(entry.path().filename().string());
      }
    }
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::unique_ptr<Scene> Scene::Load(const std::string& name_or_path) {
  return LoadSceneCatalogue(ResolveCatalogue(name_or_path));
}

Scene::~Scene() {
  if (model_) mj_deleteModel(model_);
}

const SceneObject* Scene::FindObject(const std::string& name) const {
  for (const SceneObject& obj : objects_) {
    if (obj.name == name) return &obj;
  }
  return nullptr;
}

std::optional<PointRef> Scene::FindPoint(const std::string& name) const {
  if (name == "palm") return PointRef{PointRef::Kind::kSite, robot_.palm_site, -1, nullptr};
  for (size_t i = 0; i < objects_.size(); ++i) {
    const SceneObject& obj = objects_[i];
    const int index = static_cast<int>(i);
    if (obj.name == name) return PointRef{PointRef::Kind::kBody, obj.body_id, index, nullptr};
    for (const Part& part : obj.parts) {
      if (part.name == name) return PointRef{PointRef::Kind::kSite, part.site_id, index, &part};
    }
  }
  return std::nullopt;
}

const Articulation* Scene::FindArticulation(const std::string& name) const {
  for (const SceneObject& obj : objects_) {
    if (obj.articulations.empty()) continue;
    if (obj.name == name) return &obj.articulations.front();
    for (const Articulation& art : obj.articulations) {
      if (art.name == name) return &art;
    }
  }
  return nullptr;
}

std::vector<std::string> Scene::ObjectNames() const {
  std::vector<std::string> names;
  for (const SceneObject& obj : objects_) names.push_back(obj.name);
  return names;
}

std::vector<std::string> Scene::PointNames() const {
  std::vector<std::string> names{"palm"};
  for (const SceneObject& obj : objects_) {
    names.push_back(obj.name);
    for (const Part& part : obj.parts) names.push_back(part.name);
  }
  return names;
}

std::vector<std::string> Scene::ArticulationNames() const {
  std::vector<std::string> names;
  for (const SceneObject& obj : objects_) {
    if (obj.articulations.empty()) continue;
    names.push_back(obj.name);
    for (const Articulation& art : obj.articulations) names.push_back(art.name);
  }
  return names;
}

int Scene::ObjectOfBody(int body_id) const {
  if (body_id < 0 || body_id >= static_cast<int>(body_object_.size())) return -1;
  return body_object_[body_id];
}

std::array<double, 3> Scene::PointPosition(const mjData* d, const PointRef& p) const {
  const mjtNum* x = p.kind == PointRef::Kind::kSite ? d->site_xpos + 3 * p.id : d->xpos + 3 * p.id;
  return {x[0], x[1], x[2]};
}

}  // namespace replan
