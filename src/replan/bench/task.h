// A benchmark task read from a task file (YAML or JSON, see docs/tasks.md): the scene, the
// instruction, the seeded randomisation of the initial state, explicit placements, hidden
// mechanisms (locks), the success predicate and the time budget.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "replan/bench/predicate.h"
#include "replan/sim/scene.h"

namespace replan {

// A closed interval [lo, hi] a value is drawn from uniformly.
struct UniformRange {
  double lo = 0;
  double hi = 0;
};

// Per-seed offsets of one movable object, added after its placement.
struct ObjectRandomisation {
  int object = -1;          // index into Scene::objects()
  UniformRange dx_m, dy_m;  // world x/y offset (m)
  UniformRange yaw_rad;     // rotation about world z (rad)
};

// One colour per seed for an object whose colour is a task parameter.
struct ColourChoice {
  int object = -1;
  std::vector<std::string> colours;  // names from TaskColourNames()
  int material = -1;                 // the `<object>_colour` material, or -1: the object's geoms
};

// An explicit initial pose of a movable object.
struct Placement {
  int object = -1;
  std::optional<std::array<double, 3>> pos_m;  // absolute position of the root body (m)
  std::optional<double> yaw_rad;               // absolute upright orientation about world z (rad)
  int on = -1;                       // object to rest on top of (centred, plus offset_m), or -1
  std::optional<PointRef> at;        // point to put the object's centre at (e.g. a crate's inside)
  std::array<double, 2> offset_m{};  // x/y offset on `on`'s top or from `at`, in its frame (m)
  std::optional<Predicate> when;     // applied only when this holds (e.g. a colour test)
};

// An initial joint value.
struct JointSetting {
  const Articulation* articulation = nullptr;
  double value = 0;  // rad or m
};

// "Hold each joint at its closed value while `unlocked_while` is false" — acts in the World only.
struct Lock {
  std::vector<const Articulation*> joints;
  Predicate unlocked_while;
};

struct Task {
  std::string id;           // the file's `id`, e.g. "buried_cube"
  std::string file;         // the task file as shown in messages
  std::string instruction;  // what the agent is told
  std::shared_ptr<const Scene> scene;
  std::vector<ColourChoice> colours;
  std::vector<ObjectRandomisation> randomised;
  std::vector<Placement> placements;
  std::vector<JointSetting> joints;
  std::vector<Lock> locks;
  Predicate success;
  double time_budget_s = 0;
  double settle_s = 0.3;  // physics run with the arm holding still before the first control step
};

// Loads a task by bare id (tasks/rc/<id>.yaml under $REPLAN_TASKS, colon-separated, then the
// source tree) or by the path of its file; loads its scene. Throws InputError naming the file,
// the line, the field and the valid choices.
Task LoadTask(const std::string& id_or_path);
// As LoadTask, with an already loaded scene (must match the file's `scene`).
Task LoadTask(const std::string& id_or_path, std::shared_ptr<const Scene> scene);

// The task file an id or path stands for; throws InputError listing the known ids.
std::filesystem::path ResolveTaskFile(const std::string& id_or_path);
// Folders searched for bare ids, in order.
std::vector<std::filesystem::path> TaskDirs();
// Every task file (*.yaml, *.yml, *.json) in `dirs`, sorted by id, numbers in ids compared as numbers (x2 before x10).
std::vector<std::filesystem::path> ListTaskFiles(const std::vector<std::filesystem::path>& dirs);

// Colour names a ColourChoice may use, and their RGBA.
const std::vector<std::string>& TaskColourNames();
std::array<float, 4> TaskColourRgba(const std::string& name);

}  // namespace replan
