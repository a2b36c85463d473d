#include "fuzz_common.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "replan/sim/mujoco_errors.h"

namespace replan::fuzz {
namespace fs = std::filesystem;

namespace {

void RemoveScratch();

fs::path MakeScratch() {
  // Prefer memory-backed storage: every input may be written to a file.
  fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
  std::string tmpl = (base / "replan-fuzz-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    std::perror("mkdtemp");
    std::abort();
  }
  std::atexit(RemoveScratch);
  return tmpl;
}

const fs::path& Scratch() {
  static const fs::path dir = MakeScratch();
  return dir;
}

void RemoveScratch() {
  std::error_code ec;
  fs::remove_all(Scratch(), ec);
}

}  // namespace

const fs::path& ScratchDir() { return Scratch(); }

void WriteFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", file.c_str());
    std::abort();
  }
}

DataPtr ReferenceData(const mjModel* m) {
  DataPtr d(mj_makeData(m), &mj_deleteData);
  mj_forward(m, d.get());
  return d;
}

const std::map<std::string, std::shared_ptr<const Scene>>& Scenes() {
  static const auto scenes = [] {
    InstallMujocoErrorHandlers();
    std::map<std::string, std::shared_ptr<const Scene>> out;
    for (const auto& entry : fs::directory_iterator(fs::path(REPLAN_SOURCE_DIR) / "scenes")) {
      if (!fs::is_regular_file(entry.path() / "catalogue.yaml")) continue;
      std::shared_ptr<const Scene> scene = Scene::Load(entry.path().string());
      out.emplace(scene->name(), std::move(scene));
    }
    return out;
  }();
  return scenes;
}

std::string TopLevelValue(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) != 0) continue;
    std::string value = line.substr(key.size() + 1);
    const size_t first = value.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    value = value.substr(first);
    const size_t last = value.find_last_not_of(" \t\r");
    return value.substr(0, last + 1);
  }
  return "";
}

void ReportUnexpected(const char* what, const char* kind, const char* message) {
  std::fprintf(stderr, "\n%s: unexpected exception %s: %s\n", what, kind, message);
  std::fflush(stderr);
  std::abort();
}

}  // namespace replan::fuzz
