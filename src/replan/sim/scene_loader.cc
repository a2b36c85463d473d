#include "replan/sim/scene_loader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "replan/common/error.h"
#include "replan/common/strings.h"
#include "replan/common/yaml_util.h"
#include "replan/sim/mujoco_errors.h"
#include "replan/sim/object_box.h"

namespace replan {
namespace fs = std::filesystem;

namespace {

// snake_case: lower-case letters and digits in words joined by single underscores.
bool IsSnakeCase(const std::string& s) {
  if (s.empty() || !(s.front() >= 'a' && s.front() <= 'z') || s.back() == '_') return false;
  char prev = 0;
  for (char c : s) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok || (c == '_' && prev == '_')) return false;
    prev = c;
  }
  return true;
}

// A snake_case spelling of `s` ("BlueMug", "blue-mug", "Blue mug" -> "blue_mug").
std::string ToSnakeCase(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (std::isupper(c)) {
      if (i > 0 && std::islower(static_cast<unsigned char>(s[i - 1])) && out.back() != '_')
        out += '_';
      out += static_cast<char>(std::tolower(c));
    } else if (std::isalnum(c)) {
      out += static_cast<char>(c);
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

const char* JointTypeName(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    default:
      return "hinge";
  }
}

// Every name of one kind of MJCF element, for "closest names" hints.
std::vector<std::string> ElementNames(const mjModel* m, mjtObj type, int count) {
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) {
    const char* n = mj_id2name(m, type, i);
    if (n && *n) names.emplace_back(n);
  }
  return names;
}

std::string BodyName(const mjModel* m, int id) {
  const char* n = mj_id2name(m, mjOBJ_BODY, id);
  return n && *n ? n : fmt::format("#{}", id);
}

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

// The 1-based line of the first occurrence of `needle` in `text`, or 0.
int LineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

// The ranges of the model's numbers (docs/tasks.md lists them).
constexpr double kMinTimestepS = 1e-5, kMaxTimestepS = 0.1;
constexpr double kMaxCoordinateM = 1000;  // |position| per coordinate, and sizes
constexpr double kMaxMassKg = 1e5;

}  // namespace

// Reads one catalogue and its MJCF into a Scene; every check throws an InputError that names
// the file and line, the object and what was expected.
class SceneLoader {
 public:
  explicit SceneLoader(fs::path catalogue)
      : catalogue_(fs::absolute(catalogue).lexically_normal()), file_(DisplayPath(catalogue_)) {}

  // Parses, loads and validates; the returned scene owns its model.
  std::unique_ptr<Scene> Load() {
    MujocoErrorContext mujoco(file_);  // MuJoCo errors while loading name the catalogue
    YAML::Node root = ParseYaml();
    scene_.reset(new Scene());
    scene_->catalogue_path_ = catalogue_.string();
    if (!root.IsMap()) Fail(root, "", "expected a map with keys scene, model, cameras, objects");
    CheckKeys(root, {"scene", "model", "cameras", "objects"}, "");
    auto [name, name_node] = RequireString(root, "scene", "");
    CheckSnakeCase(name, name_node, "scene: ");
    scene_->name_ = name;
    LoadModel(root);
    m_ = scene_->model_;
    scene_->robot_ = Robot::FromModel(m_, model_display_);
    LoadCameras(root);
    LoadObjects(root);
    return std::move(scene_);
  }

 private:
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& context,
                         const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}{}", file_, at.Mark().line + 1, context, what));
  }

  YAML::Node ParseYaml() const { return LoadYamlFile(catalogue_, file_); }

  // Rejects a name that is not snake_case, suggesting a spelling that is.
  void CheckSnakeCase(const std::string& name, const YAML::Node& at,
                      const std::string& context) const {
    if (IsSnakeCase(name)) return;
    std::string fixed = ToSnakeCase(name);
    Fail(at, context,
         fmt::format("name '{}' is not snake_case (lower-case words joined by '_'){}",
                     Printable(name),
                     IsSnakeCase(fixed) ? fmt::format("; did you mean '{}'?", fixed) : ""));
  }

  // The scalar under `key` if there is one, for naming an entry before it is validated.
  static std::string PeekName(const YAML::Node& map, const char* key = "name") {
    YAML::Node value = map[key];
    return value.IsDefined() && value.IsScalar() ? value.Scalar() : "";
  }

  // Rejects keys outside `valid`, naming the valid ones.
  void CheckKeys(const YAML::Node& map, const std::vector<std::string>& valid,
                 const std::string& context) const {
    if (auto unknown = FindUnknownKey(map, valid)) {
      Fail(unknown->second, context, UnknownKeyMessage(unknown->first, valid));
    }
  }

  // A required map entry; the map itself is the position when it is missing.
  YAML::Node Require(const YAML::Node& map, const std::string& key,
                     const std::string& context) const {
    YAML::Node value = map[key];
    if (IsAbsent(value)) Fail(map, context, fmt::format("missing required key '{}'", key));
    return value;
  }

  std::pair<std::string, YAML::Node> RequireString(const YAML::Node& map, const std::string& key,
                                                   const std::string& context) const {
    YAML::Node value = Require(map, key, context);
    if (auto problem = NonEmptyStringProblem(value)) {
      Fail(value, context, fmt::format("'{}' {}", key, *problem));
    }
    return {value.Scalar(), value};
  }

  std::string OptionalString(const YAML::Node& map, const std::string& key,
                             const std::string& context) const {
    YAML::Node value = map[key];
    if (IsAbsent(value)) return "";
    if (!value.IsScalar()) Fail(value, context, fmt::format("'{}' must be a string", key));
    return value.Scalar();
  }

  // The index in `choices` of the optional scalar under `key`, or -1 when it is absent; any
  // other value fails with "<key> '<value>' must be <must_be>".
  int OptionalChoice(const YAML::Node& map, const char* key,
                     const std::vector<std::string>& choices, const std::string& must_be,
                     const std::string& context) const {
    YAML::Node value = map[key];
    if (IsAbsent(value)) return -1;
    const std::string v = value.IsScalar() ? value.Scalar() : "";
    for (size_t i = 0; i < choices.size(); ++i) {
      if (v == choices[i]) return static_cast<int>(i);
    }
    Fail(value, context, fmt::format("{} '{}' must be {}", key, Printable(v), must_be));
  }

  std::pair<double, YAML::Node> RequireNumber(const YAML::Node& map, const std::string& key,
                                              const std::string& context) const {
    YAML::Node value = Require(map, key, context);
    if (auto problem = NumberProblem(value)) {
      Fail(value, context, fmt::format("'{}' {}", key, *problem));
    }
    return {AsNumber(value), value};
  }

  // An optional list of maps.
  YAML::Node OptionalList(const YAML::Node& map, const std::string& key,
                          const std::string& context) const {
    YAML::Node value = map[key];
    if (IsAbsent(value)) return YAML::Node(YAML::NodeType::Sequence);
    if (!value.IsSequence()) Fail(value, context, fmt::format("'{}' must be a list", key));
    for (const YAML::Node& item : value) {
      if (!item.IsMap()) Fail(item, context, fmt::format("each entry of '{}' must be a map", key));
    }
    return value;
  }

  // Resolves an MJCF element by name or fails with the closest of `candidates` (default: every
  // element of that kind).
  int Resolve(mjtObj type, int count, const char* kind, const char* kinds, const std::string& name,
              const YAML::Node& at, const std::string& context,
              std::vector<std::string> candidates = {}) const {
    int id = mj_name2id(m_, type, name.c_str());
    if (id < 0) {
      if (candidates.empty()) candidates = ElementNames(m_, type, count);
      std::vector<std::string> close = ClosestNames(name, candidates);
      Fail(at, context,
           fmt::format("{} '{}' not found in {}; closest {}: {}", kind, Printable(name),
                       model_name_, kinds,
                       close.empty() ? "(none)" : JoinNames(close)));
    }
    return id;
  }

  // Names of the sites (or joints) on the bodies of the object at `index`.
  std::vector<std::string> NamesOnObject(mjtObj type, int index) const {
    const int count = type == mjOBJ_SITE ? m_->nsite : m_->njnt;
    const int* body_of = type == mjOBJ_SITE ? m_->site_bodyid : m_->jnt_bodyid;
    std::vector<std::string> names;
    for (int i = 0; i < count; ++i) {
      const char* n = mj_id2name(m_, type, i);
      if (n && *n && BelongsTo(index, body_of[i])) names.emplace_back(n);
    }
    return names;
  }

  // Claims a full name in the one namespace shared by objects, parts and articulations.
  void ClaimName(const std::string& full, const std::string& what, const YAML::Node& at,
                 const std::string& context) {
    auto [it, fresh] =
        used_names_.emplace(full, fmt::format("{} (line {})", what, at.Mark().line + 1));
    if (!fresh) {
      Fail(at, context, fmt::format("name '{}' is already used by {}", full, it->second));
    }
  }

  void LoadModel(const YAML::Node& root) {
    auto [model, node] = RequireString(root, "model", "");
    fs::path path = catalogue_.parent_path() / model;
    model_name_ = model;
    model_display_ = DisplayPath(path);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      Fail(node, "",
           fmt::format("model file '{}' not found (looked for {})", model, model_display_));
    }
    char error[1024] = "";
    mjModel* m = mj_loadXML(path.string().c_str(), nullptr, error, sizeof(error));
    if (!m) {
      std::string message = error;
      while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) {
        message.pop_back();
      }
      // One line: MuJoCo separates the problem from the element and line with blank lines.
      std::string flat;
      for (char c : message) {
        if (c == '\n') c = ' ';
        if (c != ' ' || flat.empty() || flat.back() != ' ') flat += c;
      }
      message = flat;
      Fail(node, "", fmt::format("MuJoCo could not load {}: {}", model_display_, message));
    }
    scene_->model_ = m;
    NameModelFile(m, model_display_);
    CheckModelNumbers(path);
  }

  // Numbers MuJoCo accepts but a simulation cannot use (a zero timestep, a NaN position, a
  // size of 1e300): each must lie in its range. The error names the model file and the line
  // where the element's name (or the attribute) first appears in it, when it does.
  void CheckModelNumbers(const fs::path& path) const {
    const mjModel* m = scene_->model_;
    std::ostringstream text;
    text << std::ifstream(path).rdbuf();
    const std::string xml = text.str();
    auto fail = [&](const std::string& needle, const std::string& what) {
      const int line = needle.empty() ? 0 : LineOf(xml, needle);
      throw InputError(line > 0 ? fmt::format("{}:{}: {}", model_display_, line, what)
                                : fmt::format("{}: {}", model_display_, what));
    };
    auto inside = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
    if (!inside(m->opt.timestep, kMinTimestepS, kMaxTimestepS)) {
      fail("timestep=", fmt::format("option timestep {} is outside [{}, {}] s", m->opt.timestep,
                                    kMinTimestepS, kMaxTimestepS));
    }
    for (int i = 0; i < 3; ++i) {
      if (!inside(m->opt.gravity[i], -kMaxCoordinateM, kMaxCoordinateM)) {
        fail("gravity=", fmt::format("option gravity {} is outside [{}, {}] m/s^2",
                                     m->opt.gravity[i], -kMaxCoordinateM, kMaxCoordinateM));
      }
    }
    struct Field {
      mjtObj type;
      const char* kind;
      int count;
      const mjtNum* values;
      int width;
      const char* attribute;
      double lo, hi;
      const char* unit;
    };
    const double c = kMaxCoordinateM;
    const Field fields[] = {
        // Geoms first: their sizes give the bodies' masses and inertias.
        {mjOBJ_GEOM, "geom", m->ngeom, m->geom_pos, 3, "pos", -c, c, "m"},
        {mjOBJ_GEOM, "geom", m->ngeom, m->geom_quat, 4, "quat", -1, 1, ""},
        {mjOBJ_GEOM, "geom", m->ngeom, m->geom_size, 3, "size", 0, c, "m"},
        {mjOBJ_BODY, "body", m->nbody, m->body_pos, 3, "pos", -c, c, "m"},
        {mjOBJ_BODY, "body", m->nbody, m->body_quat, 4, "quat", -1, 1, ""},
        {mjOBJ_BODY, "body", m->nbody, m->body_mass, 1, "mass", 0, kMaxMassKg, "kg"},
        {mjOBJ_BODY, "body", m->nbody, m->body_inertia, 3, "inertia", 0, kMaxMassKg, "kg m^2"},
        {mjOBJ_SITE, "site", m->nsite, m->site_pos, 3, "pos", -c, c, "m"},
        {mjOBJ_SITE, "site", m->nsite, m->site_size, 3, "size", 0, c, "m"},
        {mjOBJ_CAMERA, "camera", m->ncam, m->cam_pos, 3, "pos", -c, c, "m"},
        {mjOBJ_JOINT, "joint", m->njnt, m->jnt_range, 2, "range", -c, c, "(rad or m)"},
    };
    for (const Field& f : fields) {
      for (int id = 0; id < f.count; ++id) {
        for (int k = 0; k < f.width; ++k) {
          const double v = f.values[f.width * id + k];
          if (inside(v, f.lo, f.hi)) continue;
          const char* name = mj_id2name(m, f.type, id);
          const bool named = name && *name;
          fail(named ? fmt::format("name=\"{}\"", name) : "",
               fmt::format("{} {}: {} {} is outside [{}, {}]{}{}", f.kind,
                           named ? fmt::format("'{}'", name) : fmt::format("#{}", id),
                           f.attribute, v, f.lo, f.hi, *f.unit ? " " : "", f.unit));
        }
      }
    }
    for (int i = 0; i < m->nq; ++i) {
      if (!inside(m->qpos0[i], -c, c)) {
        fail("", fmt::format("qpos0[{}] {} is outside [{}, {}]", i, m->qpos0[i], -c, c));
      }
    }
  }

  void LoadCameras(const YAML::Node& root) {
    YAML::Node cameras = Require(root, "cameras", "");
    if (!cameras.IsMap()) Fail(cameras, "", "'cameras' must be a map with keys scene, wrist");
    CheckKeys(cameras, {"scene", "wrist"}, "cameras: ");
    for (const char* key : {"scene", "wrist"}) {
      auto [camera, node] = RequireString(cameras, key, "cameras: ");
      Resolve(mjOBJ_CAMERA, m_->ncam, "camera", "cameras", camera, node, "cameras: ");
      (std::string(key) == "scene" ? scene_->scene_camera_ : scene_->wrist_camera_) = camera;
    }
  }

  void LoadObjects(const YAML::Node& root) {
    YAML::Node objects = Require(root, "objects", "");
    if (!objects.IsSequence()) Fail(objects, "", "'objects' must be a list");
    used_names_.emplace("palm", "the robot's palm");
    scene_->body_object_.assign(m_->nbody, -1);
    scene_->body_object_names_.assign(m_->nbody, "");
    mjData* d = mj_makeData(m_);  // at qpos0
    mj_kinematics(m_, d);
    try {
      for (const YAML::Node& item : objects) {
        if (!item.IsMap()) Fail(item, "", "each entry of 'objects' must be a map");
        LoadObject(item, d);
      }
    } catch (...) {
      mj_deleteData(d);
      throw;
    }
    mj_deleteData(d);
  }

  void LoadObject(const YAML::Node& node, const mjData* d) {
    const std::string peek = PeekName(node);
    const std::string early = peek.empty() ? "object: " : fmt::format("object '{}': ", peek);
    CheckKeys(node, {"name", "category", "colour", "description", "body", "parts", "articulations"},
              early);
    SceneObject obj;
    auto [name, name_node] = RequireString(node, "name", early);
    const std::string context = fmt::format("object '{}': ", name);
    CheckSnakeCase(name, name_node, context);
    ClaimName(name, fmt::format("object '{}'", name), name_node, context);
    obj.name = name;
    obj.category = RequireString(node, "category", context).first;
    obj.colour = RequireString(node, "colour", context).first;
    obj.description = OptionalString(node, "description", context);

    auto [body, body_node] = RequireString(node, "body", context);
    obj.body_id = Resolve(mjOBJ_BODY, m_->nbody, "body", "bodies", body, body_node, context);
    if (obj.body_id == 0) Fail(body_node, context, "body 'world' cannot be an object");
    if (scene_->robot_.OwnsBody(obj.body_id)) {
      Fail(body_node, context, fmt::format("body '{}' belongs to the robot", body));
    }
    ClaimBodies(obj, body_node, context);

    const int jnt = m_->body_jntadr[obj.body_id];
    if (m_->body_jntnum[obj.body_id] > 0 && m_->jnt_type[jnt] == mjJNT_FREE) {
      obj.movable = true;
      obj.free_qpos_adr = m_->jnt_qposadr[jnt];
    }
    obj.half_extents = BoundingHalfExtents(m_, d, obj.body_id, obj.body_ids);

    const int index = static_cast<int>(scene_->objects_.size());
    for (const YAML::Node& part : OptionalList(node, "parts", context)) {
      obj.parts.push_back(LoadPart(part, obj, index, context));
    }
    for (const YAML::Node& art : OptionalList(node, "articulations", context)) {
      obj.articulations.push_back(LoadArticulation(art, obj, index, context));
    }
    scene_->objects_.push_back(std::move(obj));
  }

  // The root body and its descendants (bodies are numbered depth first).
  void ClaimBodies(SceneObject& obj, const YAML::Node& at, const std::string& context) {
    const int index = static_cast<int>(scene_->objects_.size());
    std::vector<bool> in_object(m_->nbody, false);
    in_object[obj.body_id] = true;
    obj.body_ids.push_back(obj.body_id);
    for (int b = obj.body_id + 1; b < m_->nbody; ++b) {
      if (in_object[m_->body_parentid[b]]) {
        in_object[b] = true;
        obj.body_ids.push_back(b);
      }
    }
    for (int b : obj.body_ids) {
      int owner = scene_->body_object_[b];
      if (owner >= 0) {
        Fail(at, context,
             fmt::format("body '{}' is already part of object '{}'", BodyName(m_, b),
                         scene_->objects_[owner].name));
      }
      if (scene_->robot_.OwnsBody(b)) {
        Fail(at, context, fmt::format("body '{}' belongs to the robot", BodyName(m_, b)));
      }
      scene_->body_object_[b] = index;
      scene_->body_object_names_[b] = obj.name;
    }
  }

  // True when `body` was claimed by the object at `index`.
  bool BelongsTo(int index, int body) const { return scene_->body_object_[body] == index; }

  Part LoadPart(const YAML::Node& node, const SceneObject& obj, int index,
                const std::string& object_context) {
    const std::string peek = PeekName(node);
    const std::string early =
        object_context + (peek.empty() ? "part: " : fmt::format("part '{}': ", peek));
    CheckKeys(node, {"name", "site", "grasp", "enter"}, early);
    auto [name, name_node] = RequireString(node, "name", early);
    const std::string context = fmt::format("{}part '{}': ", object_context, name);
    CheckSnakeCase(name, name_node, context);
    Part part;
    part.name = obj.name + "_" + name;
    ClaimName(part.name, fmt::format("part '{}' of object '{}'", name, obj.name), name_node,
              context);

    auto [site, site_node] = RequireString(node, "site", context);
    part.site_id = Resolve(mjOBJ_SITE, m_->nsite, "site", "sites", site, site_node, context,
                           NamesOnObject(mjOBJ_SITE, index));
    const int body = m_->site_bodyid[part.site_id];
    if (!BelongsTo(index, body)) {
      Fail(site_node, context,
           fmt::format("site '{}' is on body '{}', which is not part of object '{}'", site,
                       BodyName(m_, body), obj.name));
    }
    part.grasp_frame =
        OptionalChoice(node, "grasp", {"top", "frame"}, "one of: frame, top", context) == 1;
    const int axis =
        OptionalChoice(node, "enter", {"x", "-x", "y", "-y", "z", "-z"},
                       fmt::format("an axis of site '{}': x, -x, y, -y, z or -z", site), context);
    if (axis >= 0) part.enter_axis[axis / 2] = axis % 2 == 0 ? 1.0 : -1.0;
    return part;
  }

  Articulation LoadArticulation(const YAML::Node& node, const SceneObject& obj, int index,
                                const std::string& object_context) {
    const std::string peek = PeekName(node);
    const std::string early =
        object_context +
        (peek.empty() ? "articulation: " : fmt::format("articulation '{}': ", peek));
    CheckKeys(node, {"name", "joint", "closed", "open"}, early);
    auto [name, name_node] = RequireString(node, "name", early);
    const std::string context = fmt::format("{}articulation '{}': ", object_context, name);
    CheckSnakeCase(name, name_node, context);
    Articulation art;
    art.name = obj.name + "_" + name;
    ClaimName(art.name, fmt::format("articulation '{}' of object '{}'", name, obj.name), name_node,
              context);

    auto [joint, joint_node] = RequireString(node, "joint", context);
    art.joint_id = Resolve(mjOBJ_JOINT, m_->njnt, "joint", "joints", joint, joint_node, context,
                           NamesOnObject(mjOBJ_JOINT, index));
    const int type = m_->jnt_type[art.joint_id];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      Fail(joint_node, context,
           fmt::format("joint '{}' is a {} joint; expected a hinge or slide joint", joint,
                       JointTypeName(type)));
    }
    const int body = m_->jnt_bodyid[art.joint_id];
    if (!BelongsTo(index, body)) {
      Fail(joint_node, context,
           fmt::format("joint '{}' is on body '{}', which is not part of object '{}'", joint,
                       BodyName(m_, body), obj.name));
    }
    art.qpos_adr = m_->jnt_qposadr[art.joint_id];
    auto [closed, closed_node] = RequireNumber(node, "closed", context);
    auto [open, open_node] = RequireNumber(node, "open", context);
    if (m_->jnt_limited[art.joint_id]) {
      const double lo = m_->jnt_range[2 * art.joint_id], hi = m_->jnt_range[2 * art.joint_id + 1];
      constexpr double kTolerance = 1e-9;
      for (auto [key, value, at] :
           {std::tuple{"closed", closed, closed_node}, std::tuple{"open", open, open_node}}) {
        if (value < lo - kTolerance || value > hi + kTolerance) {
          Fail(at, context,
               fmt::format("{} value {} is outside the range [{}, {}] of joint '{}' in {}", key,
                           value, lo, hi, joint, model_name_));
        }
      }
    }
    for (auto [key, value, at] :
         {std::tuple{"closed", closed, closed_node}, std::tuple{"open", open, open_node}}) {
      if (!(std::abs(value) <= kMaxCoordinateM)) {
        Fail(at, context, fmt::format("{} value {} is outside [{}, {}]", key, value,
                                      -kMaxCoordinateM, kMaxCoordinateM));
      }
    }
    if (closed == open) {
      Fail(open_node, context, fmt::format("open value {} equals the closed value", open));
    }
    art.closed = closed;
    art.open = open;
    return art;
  }

  fs::path catalogue_;
  std::string file_;           // catalogue path as shown in messages
  std::string model_name_;     // the model file as the catalogue names it
  std::string model_display_;  // the model path as shown in messages
  std::unique_ptr<Scene> scene_;
  const mjModel* m_ = nullptr;
  std::map<std::string, std::string> used_names_;  // full name -> what uses it
};

std::unique_ptr<Scene> LoadSceneCatalogue(const fs::path& catalogue) {
  return SceneLoader(catalogue).Load();
}

}  // namespace replan
