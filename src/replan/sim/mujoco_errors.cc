#include "replan/sim/mujoco_errors.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>
#include <spdlog/spdlog.h>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "replan/common/strings.h"

namespace replan {
namespace {

thread_local std::vector<std::string> contexts;

std::mutex model_files_mutex;
std::map<std::string, std::string> model_files;  // model name -> its file

std::string Describe(const char* kind, const char* message) {
  std::string text = message ? message : "";
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  text = Printable(text);
  while (!text.empty() && text.back() == ' ') text.pop_back();
  const std::string what = fmt::format("MuJoCo {}: {}", kind, text);
  return contexts.empty() ? what : Printable(contexts.back()) + ": " + what;
}

// Must not return: MuJoCo's state after an error is not meant to be used further.
[[noreturn]] void ThrowError(const char* message) { throw MujocoError(Describe("error", message)); }

void LogWarning(const char* message) { spdlog::warn("{}", Describe("warning", message)); }

}  // namespace

void InstallMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = &ThrowError;
    mju_user_warning = &LogWarning;
  });
}

void NameModelFile(const mjModel* m, const std::string& file) {
  std::lock_guard<std::mutex> lock(model_files_mutex);
  model_files[m->names] = file;
}

std::string ModelDescription(const mjModel* m) {
  std::lock_guard<std::mutex> lock(model_files_mutex);
  auto it = model_files.find(m->names);
  return it != model_files.end() ? it->second : fmt::format("model '{}'", m->names);
}

MujocoErrorContext::MujocoErrorContext(std::string what) {
  InstallMujocoErrorHandlers();
  contexts.push_back(std::move(what));
}

MujocoErrorContext::~MujocoErrorContext() { contexts.pop_back(); }

}  // namespace replan
