// MuJoCo's errors as C++ exceptions. MuJoCo's own handler prints "Press Enter to exit", waits
// on stdin and exits; ours throws MujocoError instead (MuJoCo is called from C++ only, and its C
// code has unwind tables, so the exception passes through its frames). Warnings go to the log
// (stderr) instead of stdout.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "replan/common/error.h"

namespace replan {

// A MuJoCo error: "<context>: MuJoCo error: <message>".
class MujocoError : public InputError {
 public:
  using InputError::InputError;
};

// Installs the handlers (mju_user_error, mju_user_warning); idempotent and thread-safe. Every
// entry point that calls MuJoCo (main, scene loading, World, Renderer) calls it.
void InstallMujocoErrorHandlers();

// Remembers that models named like `m` (the MJCF's <mujoco model=...>) come from `file`, for
// messages about copies of it (a World's model, a Renderer's); the file loaded last counts.
void NameModelFile(const mjModel* m, const std::string& file);
// `file` as NameModelFile() recorded it for `m`'s name, else "model '<name>'".
std::string ModelDescription(const mjModel* m);

// While alive, MuJoCo errors and warnings raised on this thread name `what` (e.g. a scene's
// model file); scopes nest, the innermost counts. Also installs the handlers.
class MujocoErrorContext {
 public:
  explicit MujocoErrorContext(std::string what);
  ~MujocoErrorContext();
  MujocoErrorContext(const MujocoErrorContext&) = delete;
  MujocoErrorContext& operator=(const MujocoErrorContext&) = delete;
};

}  // namespace replan
