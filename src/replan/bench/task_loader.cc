// Reads task files. Every check throws an InputError "<file>:<line>: <field>: <what>", naming
// the valid choices (closest scene names for unknown objects, the valid keys for unknown keys).
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "replan/bench/solution.h"
#include "replan/bench/task.h"
#include "replan/common/search_path.h"
#include "replan/common/error.h"
#include "replan/common/strings.h"
#include "replan/common/yaml_util.h"

namespace replan {
namespace fs = std::filesystem;

namespace {

// The range of every number a task file holds (docs/tasks.md lists them).
constexpr double kMaxTimeBudgetS = 3600;  // time_budget_s in (0, this]
constexpr double kMaxSettleS = 10;        // settle_s in [0, this]
constexpr double kMaxPositionM = 10;      // |pos|, |offset|, |dx|, |dy| per coordinate
constexpr double kMaxYawRad = 6.3;        // |yaw| of placements and yaw ranges (one turn)
constexpr double kMaxJointValue = 100;    // |initial joint value| of a joint without limits

// The path shown in messages: relative to the source tree when inside it.
std::string DisplayPath(const fs::path& path) {
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(path, ec);
  if (ec) return path.string();
  fs::path root = fs::weakly_canonical(fs::path(REPLAN_SOURCE_DIR), ec);
  if (!ec) {
    fs::path rel = abs.lexically_relative(root);
    if (!rel.empty() && *rel.begin() != "..") return rel.string();
  }
  return abs.string();
}

std::string Join(const std::string& field, const std::string& key) {
  return field.empty() ? key : field + "." + key;
}

class TaskLoader {
 public:
  TaskLoader(const fs::path& file, std::shared_ptr<const Scene> scene)
      : path_(file), file_(DisplayPath(file)), scene_(std::move(scene)) {}

  Task Load() {
    YAML::Node root = ParseYaml();
    if (!root.IsMap()) {
      Fail(root, "", "expected a map with keys id, scene, instruction, success, time_budget_s");
    }
    CheckKeys(root, "",
              {"id", "scene", "instruction", "randomisation", "initial", "mechanisms", "success",
               "time_budget_s", "settle_s"});
    task_.file = file_;
    task_.id = RequireString(root, "id", "").first;
    task_.instruction = RequireString(root, "instruction", "").first;
    LoadScene(root);
    YAML::Node budget = Require(root, "time_budget_s", "");
    task_.time_budget_s = Bounded(budget, "time_budget_s", 0, kMaxTimeBudgetS, "s", true);
    if (root["settle_s"].IsDefined()) {
      task_.settle_s = Bounded(root["settle_s"], "settle_s", 0, kMaxSettleS, "s");
    }
    LoadRandomisation(root["randomisation"]);
    LoadInitial(root["initial"]);
    LoadMechanisms(root["mechanisms"]);
    auto [success, node] = RequireString(root, "success", "");
    task_.success = ParsePredicate(success, node, "success");
    return std::move(task_);
  }

 private:
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& field,
                         const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}{}", file_, at.Mark().line + 1,
                                 field.empty() ? "" : field + ": ", what));
  }

  YAML::Node ParseYaml() const { return LoadYamlFile(path_, file_); }

  void CheckKeys(const YAML::Node& map, const std::string& field,
                 const std::vector<std::string>& valid) const {
    if (auto unknown = FindUnknownKey(map, valid)) {
      Fail(unknown->second, field, UnknownKeyMessage(unknown->first, valid));
    }
  }

  YAML::Node Require(const YAML::Node& map, const std::string& key,
                     const std::string& field) const {
    YAML::Node value = map[key];
    if (IsAbsent(value)) Fail(map, field, fmt::format("missing required key '{}'", key));
    return value;
  }

  std::pair<std::string, YAML::Node> RequireString(const YAML::Node& map, const std::string& key,
                                                   const std::string& field) const {
    YAML::Node value = Require(map, key, field);
    if (auto problem = NonEmptyStringProblem(value)) Fail(value, Join(field, key), *problem);
    return {value.Scalar(), value};
  }

  double Number(const YAML::Node& value, const std::string& field) const {
    if (auto problem = NumberProblem(value)) Fail(value, field, *problem);
    return AsNumber(value);
  }

  // A number within [lo, hi] (`lo_open`: (lo, hi]).
  double Bounded(const YAML::Node& value, const std::string& field, double lo, double hi,
                 const char* unit, bool lo_open = false) const {
    const double v = Number(value, field);
    if (auto problem = RangeProblem(v, lo, hi, unit, lo_open)) Fail(value, field, *problem);
    return v;
  }

  // A list of exactly `n` numbers, each within [-limit, limit].
  std::vector<double> Numbers(const YAML::Node& value, const std::string& field, size_t n,
                              const char* what, double limit, const char* unit) const {
    if (!value.IsSequence() || value.size() != n) {
      Fail(value, field, fmt::format("must be {}", what));
    }
    std::vector<double> out;
    for (const YAML::Node& item : value) out.push_back(Bounded(item, field, -limit, limit, unit));
    return out;
  }

  UniformRange Range(const YAML::Node& value, const std::string& field, double limit,
                     const char* unit) const {
    std::vector<double> v = Numbers(value, field, 2, "a range [lo, hi]", limit, unit);
    if (v[0] > v[1]) Fail(value, field, fmt::format("range [{}, {}] has lo > hi", v[0], v[1]));
    return {v[0], v[1]};
  }

  // A map that may be absent or empty.
  YAML::Node OptionalMap(const YAML::Node& value, const std::string& field) const {
    if (IsAbsent(value)) return YAML::Node(YAML::NodeType::Map);
    if (!value.IsMap()) Fail(value, field, "must be a map");
    return value;
  }

  void LoadScene(const YAML::Node& root) {
    auto [name, node] = RequireString(root, "scene", "");
    task_.scene = scene_;
    if (scene_) {
      if (scene_->name() != name) {
        Fail(node, "scene",
             fmt::format("task is for scene '{}', but scene '{}' was given", Printable(name),
                         scene_->name()));
      }
      return;
    }
    try {
      scene_ = Scene::Load(name);
    } catch (const InputError& e) {
      Fail(node, "scene", e.what());
    }
    task_.scene = scene_;
  }

  int ResolveObject(const YAML::Node& at, const std::string& name, const std::string& field,
                    bool movable) const {
    const auto& objects = scene_->objects();
    std::vector<std::string> candidates;
    for (size_t i = 0; i < objects.size(); ++i) {
      if (objects[i].name == name) {
        if (movable && !objects[i].movable) {
          Fail(
              at, field,
              fmt::format("object '{}' is fixed in scene '{}' (no free joint); movable objects: {}",
                          name, scene_->name(), JoinNames(MovableNames())));
        }
        return static_cast<int>(i);
      }
    }
    std::vector<std::string> close =
        ClosestNames(name, movable ? MovableNames() : scene_->ObjectNames());
    Fail(at, field,
         fmt::format("unknown object '{}' in scene '{}'; closest objects: {}", Printable(name),
                     scene_->name(),
                     close.empty() ? "(none)" : JoinNames(close)));
  }

  std::vector<std::string> MovableNames() const {
    std::vector<std::string> names;
    for (const auto& obj : scene_->objects()) {
      if (obj.movable) names.push_back(obj.name);
    }
    return names;
  }

  const Articulation* ResolveArticulation(const YAML::Node& at, const std::string& name,
                                          const std::string& field) const {
    const Articulation* art = scene_->FindArticulation(name);
    if (!art) {
      std::vector<std::string> close = ClosestNames(name, scene_->ArticulationNames());
      Fail(at, field,
           fmt::format("unknown articulation '{}' in scene '{}'; closest articulations: {}",
                       Printable(name),
                       scene_->name(), close.empty() ? "(none)" : JoinNames(close)));
    }
    return art;
  }

  // Parses a predicate; errors name the field, the column and show the text with a caret.
  Predicate ParsePredicate(const std::string& text, const YAML::Node& at, const std::string& field,
                           bool may_render = true) const {
    try {
      Predicate p = Predicate::Parse(text, *scene_);
      if (!may_render && p.needs_renderer()) {
        Fail(at, field,
             "visible() is only allowed in 'success': this predicate is checked without a camera");
      }
      return p;
    } catch (const PredicateError& e) {
      // The text around the column (at most kExcerpt characters), with a caret under it.
      constexpr size_t kExcerpt = 100;
      const size_t column = static_cast<size_t>(std::max(1, e.column())) - 1;
      const size_t begin = column > kExcerpt / 2 ? column - kExcerpt / 2 : 0;
      const std::string head = begin > 0 ? "..." : "";
      std::string excerpt = text.substr(begin, kExcerpt);
      if (begin + kExcerpt < text.size()) excerpt += "...";
      Fail(at, field,
           fmt::format("column {}: {}\n    {}{}\n    {}^", e.column(), e.message(), head,
                       excerpt, std::string(head.size() + column - begin, ' ')));
    }
  }

  void LoadRandomisation(const YAML::Node& value) {
    const std::string field = "randomisation";
    YAML::Node node = OptionalMap(value, field);
    CheckKeys(node, field, {"objects", "colours"});
    const std::string objects_field = Join(field, "objects");
    YAML::Node objects = OptionalMap(node["objects"], objects_field);
    for (auto it = objects.begin(); it != objects.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string f = Join(objects_field, name);
      ObjectRandomisation r;
      r.object = ResolveObject(it->first, name, objects_field, true);
      YAML::Node ranges = it->second;
      if (!ranges.IsMap()) Fail(ranges, f, "must be a map with keys dx, dy, yaw");
      CheckKeys(ranges, f, {"dx", "dy", "yaw"});
      if (ranges["dx"].IsDefined()) r.dx_m = Range(ranges["dx"], Join(f, "dx"), kMaxPositionM, "m");
      if (ranges["dy"].IsDefined()) r.dy_m = Range(ranges["dy"], Join(f, "dy"), kMaxPositionM, "m");
      if (ranges["yaw"].IsDefined()) {
        r.yaw_rad = Range(ranges["yaw"], Join(f, "yaw"), kMaxYawRad, "rad");
      }
      task_.randomised.push_back(r);
    }
    const std::string colours_field = Join(field, "colours");
    YAML::Node colours = OptionalMap(node["colours"], colours_field);
    for (auto it = colours.begin(); it != colours.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string f = Join(colours_field, name);
      ColourChoice c;
      c.object = ResolveObject(it->first, name, colours_field, false);
      YAML::Node list = it->second;
      if (!list.IsSequence() || list.size() == 0)
        Fail(list, f, "must be a non-empty list of colours");
      for (const YAML::Node& item : list) {
        const std::string colour = item.IsScalar() ? item.Scalar() : "";
        const auto& valid = TaskColourNames();
        if (std::find(valid.begin(), valid.end(), colour) == valid.end()) {
          Fail(item, f,
               fmt::format("unknown colour '{}'; valid colours: {}", Printable(colour),
                           JoinNames(valid)));
        }
        c.colours.push_back(colour);
      }
      CheckRecolourable(c, it->first, f);
      task_.colours.push_back(c);
    }
  }

  // The colour lives in the material `<object>_colour` or in the rgba of geoms without material.
  void CheckRecolourable(ColourChoice& c, const YAML::Node& at, const std::string& field) const {
    const mjModel* m = scene_->model();
    const SceneObject& obj = scene_->objects()[c.object];
    c.material = mj_name2id(m, mjOBJ_MATERIAL, (obj.name + "_colour").c_str());
    if (c.material >= 0) return;
    std::vector<bool> in_object(m->nbody, false);
    for (int b : obj.body_ids) in_object[b] = true;
    for (int g = 0; g < m->ngeom; ++g) {
      if (in_object[m->geom_bodyid[g]] && m->geom_matid[g] >= 0) {
        Fail(at, field,
             fmt::format(
                 "object '{}' has geoms with materials; name its colour material '{}_colour' "
                 "in the scene's MJCF so the task can recolour it",
                 obj.name, obj.name));
      }
    }
  }

  void LoadInitial(const YAML::Node& value) {
    const std::string field = "initial";
    YAML::Node node = OptionalMap(value, field);
    CheckKeys(node, field, {"objects", "joints"});
    const std::string objects_field = Join(field, "objects");
    YAML::Node objects = OptionalMap(node["objects"], objects_field);
    for (auto it = objects.begin(); it != objects.end(); ++it) {
      const std::string name = it->first.Scalar();
      const std::string f = Join(objects_field, name);
      Placement p;
      p.object = ResolveObject(it->first, name, objects_field, true);
      YAML::Node spec = it->second;
      if (!spec.IsMap()) Fail(spec, f, "must be a map with keys pos, yaw, on, at, offset, when");
      CheckKeys(spec, f, {"pos", "yaw", "on", "at", "offset", "when"});
      if (spec["pos"].IsDefined()) {
        auto v = Numbers(spec["pos"], Join(f, "pos"), 3, "a position [x, y, z] in metres",
                         kMaxPositionM, "m");
        p.pos_m = std::array<double, 3>{v[0], v[1], v[2]};
      }
      if (spec["yaw"].IsDefined()) {
        p.yaw_rad = Bounded(spec["yaw"], Join(f, "yaw"), -kMaxYawRad, kMaxYawRad, "rad");
      }
      if (spec["on"].IsDefined()) {
        YAML::Node on = spec["on"];
        if (!on.IsScalar()) Fail(on, Join(f, "on"), "must be an object name");
        p.on = ResolveObject(on, on.Scalar(), Join(f, "on"), false);
        if (p.on == p.object)
          Fail(on, Join(f, "on"), fmt::format("'{}' cannot rest on itself", name));
        if (p.pos_m) Fail(on, f, "give either 'pos' or 'on', not both");
      }
      if (spec["at"].IsDefined()) {
        YAML::Node at = spec["at"];
        if (!at.IsScalar()) Fail(at, Join(f, "at"), "must be a point name");
        auto point = scene_->FindPoint(at.Scalar());
        if (!point || point->object < 0) {
          std::vector<std::string> close = ClosestNames(at.Scalar(), scene_->PointNames());
          Fail(at, Join(f, "at"),
               fmt::format("unknown point '{}' in scene '{}'; closest points: {}",
                           Printable(at.Scalar()),
                           scene_->name(), close.empty() ? "(none)" : JoinNames(close)));
        }
        if (point->object == p.object) Fail(at, Join(f, "at"), "must be a point of another object");
        if (p.pos_m || p.on >= 0) Fail(at, f, "give one of 'pos', 'on' and 'at'");
        p.at = point;
      }
      if (spec["offset"].IsDefined()) {
        if (p.on < 0 && !p.at) Fail(spec["offset"], Join(f, "offset"), "needs 'on' or 'at'");
        auto v = Numbers(spec["offset"], Join(f, "offset"), 2, "an offset [dx, dy] in metres",
                         kMaxPositionM, "m");
        p.offset_m = {v[0], v[1]};
      }
      if (spec["when"].IsDefined()) {
        YAML::Node when = spec["when"];
        if (!when.IsScalar()) Fail(when, Join(f, "when"), "must be a predicate");
        p.when = ParsePredicate(when.Scalar(), when, Join(f, "when"), false);
      }
      task_.placements.push_back(std::move(p));
    }
    const std::string joints_field = Join(field, "joints");
    YAML::Node joints = OptionalMap(node["joints"], joints_field);
    for (auto it = joints.begin(); it != joints.end(); ++it) {
      const std::string name = it->first.Scalar();
      JointSetting s;
      s.articulation = ResolveArticulation(it->first, name, joints_field);
      s.value = Bounded(it->second, Join(joints_field, name), -kMaxJointValue, kMaxJointValue,
                        "(rad or m)");
      const mjModel* m = scene_->model();
      const int j = s.articulation->joint_id;
      if (m->jnt_limited[j] &&
          (s.value < m->jnt_range[2 * j] - 1e-9 || s.value > m->jnt_range[2 * j + 1] + 1e-9)) {
        Fail(it->second, Join(joints_field, name),
             fmt::format("value {} is outside the joint's range [{}, {}]", s.value,
                         m->jnt_range[2 * j], m->jnt_range[2 * j + 1]));
      }
      task_.joints.push_back(s);
    }
  }

  void LoadMechanisms(const YAML::Node& value) {
    const std::string field = "mechanisms";
    if (IsAbsent(value)) return;
    if (!value.IsSequence())
      Fail(value, field, "must be a list of mechanisms such as {lock: ..., unlocked_while: ...}");
    for (size_t i = 0; i < value.size(); ++i) {
      const YAML::Node item = value[i];
      const std::string f = fmt::format("{}[{}]", field, i);
      if (!item.IsMap()) Fail(item, f, "must be a map with keys lock, unlocked_while");
      CheckKeys(item, f, {"lock", "unlocked_while"});
      Lock lock;
      YAML::Node joints = Require(item, "lock", f);
      const std::string lf = Join(f, "lock");
      if (joints.IsScalar()) {
        lock.joints.push_back(ResolveArticulation(joints, joints.Scalar(), lf));
      } else if (joints.IsSequence() && joints.size() > 0) {
        for (const YAML::Node& j : joints) {
          if (!j.IsScalar()) Fail(j, lf, "must be an articulation name");
          lock.joints.push_back(ResolveArticulation(j, j.Scalar(), lf));
        }
      } else {
        Fail(joints, lf, "must be an articulation name or a list of them");
      }
      auto [text, node] = RequireString(item, "unlocked_while", f);
      lock.unlocked_while = ParsePredicate(text, node, Join(f, "unlocked_while"), false);
      task_.locks.push_back(std::move(lock));
    }
  }

  fs::path path_;
  std::string file_;
  std::shared_ptr<const Scene> scene_;
  Task task_;
};

constexpr const char* kTaskExtensions[] = {".yaml", ".yml", ".json"};

bool IsTaskFile(const fs::path& p) {
  for (const char* ext : kTaskExtensions) {
    if (p.extension() == ext) return true;
  }
  return false;
}

// "t10" sorts after "t9": compare the text before the number, then the number.
bool IdLess(const fs::path& a, const fs::path& b) {
  auto split = [](const std::string& s) {
    size_t i = s.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1]))) --i;
    long n = i < s.size() ? std::strtol(s.c_str() + i, nullptr, 10) : -1;
    return std::pair{s.substr(0, i), n};
  };
  return split(a.stem().string()) < split(b.stem().string());
}

}  // namespace

std::vector<fs::path> TaskDirs() { return SearchPath("REPLAN_TASKS", "tasks/rc"); }

std::vector<fs::path> ListTaskFiles(const std::vector<fs::path>& dirs) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const fs::path& dir : dirs) {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.is_regular_file(ec) && IsTaskFile(entry.path()) && !IsSolutionFile(entry.path())) {
        files.push_back(entry.path());
      }
    }
  }
  std::stable_sort(files.begin(), files.end(), IdLess);
  return files;
}

fs::path ResolveTaskFile(const std::string& id_or_path) {
  const fs::path given(id_or_path);
  const bool bare = id_or_path.find('/') == std::string::npos && !IsTaskFile(given);
  std::error_code ec;
  if (!bare) {
    if (fs::is_regular_file(given, ec)) return given;
    throw InputError(fmt::format("{}: no such task file", Printable(id_or_path)));
  }
  const std::vector<fs::path> dirs = TaskDirs();
  std::vector<std::string> ids, searched;
  for (const fs::path& dir : dirs) {
    for (const char* ext : kTaskExtensions) {
      fs::path file = dir / (id_or_path + ext);
      if (fs::is_regular_file(file, ec)) return file;
    }
    searched.push_back(DisplayPath(dir));
  }
  for (const fs::path& file : ListTaskFiles(dirs)) ids.push_back(file.stem().string());
  throw InputError(fmt::format("task '{}' not found in {}; known tasks: {}",
                               Printable(id_or_path),
                               JoinNames(searched), ids.empty() ? "(none)" : JoinNames(ids)));
}

Task LoadTask(const std::string& id_or_path) { return LoadTask(id_or_path, nullptr); }

Task LoadTask(const std::string& id_or_path, std::shared_ptr<const Scene> scene) {
  return TaskLoader(ResolveTaskFile(id_or_path), std::move(scene)).Load();
}

const std::vector<std::string>& TaskColourNames() {
  static const std::vector<std::string> names = {"red",    "yellow", "green", "blue", "orange",
                                                 "purple", "white",  "black", "grey", "brown"};
  return names;
}

std::array<float, 4> TaskColourRgba(const std::string& name) {
  static const std::array<float, 4> rgba[] = {{0.85f, 0.10f, 0.10f, 1}, {0.95f, 0.85f, 0.10f, 1},
                                              {0.15f, 0.70f, 0.20f, 1}, {0.10f, 0.30f, 0.85f, 1},
                                              {0.95f, 0.50f, 0.10f, 1}, {0.55f, 0.20f, 0.70f, 1},
                                              {0.92f, 0.92f, 0.92f, 1}, {0.08f, 0.08f, 0.08f, 1},
                                              {0.50f, 0.50f, 0.50f, 1}, {0.55f, 0.35f, 0.18f, 1}};
  const auto& names = TaskColourNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return rgba[i];
  }
  throw InputError(
      fmt::format("unknown colour '{}'; valid colours: {}", Printable(name), JoinNames(names)));
}

}  // namespace replan
