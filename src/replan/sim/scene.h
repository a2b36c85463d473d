// A scene package: an MJCF model plus a catalogue of the objects an agent may name.
//
// Package layout: scenes/<name>/catalogue.yaml, which names its MJCF file. The catalogue declares
// every object (name, category, colour, root body, parts, articulations) and the cameras. Every
// name is resolved to MuJoCo ids once at load; anything unknown is an InputError naming the file,
// the object and what was expected.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "replan/sim/robot.h"

namespace replan {

// A named point of an object, exposed to programs as `<object>_<part>`.
struct Part {
  std::string name;       // full name, e.g. "wooden_cabinet_right_handle"
  int site_id = -1;       // MJCF site that marks the point
  bool grasp_frame = false;  // true: the site's frame is the gripper frame to approach with
  // The way into the part (a cabinet's inside is entered through its front), as a unit axis of
  // the site's frame; all zero when the catalogue declares none (`enter: x|-x|y|-y|z|-z`).
  std::array<double, 3> enter_axis{};
  bool has_enter() const { return enter_axis[0] != 0 || enter_axis[1] != 0 || enter_axis[2] != 0; }
};

// A joint an agent may drive with set_joint_fraction_reward.
struct Articulation {
  std::string name;       // full name, e.g. "wooden_cabinet_right_door"
  int joint_id = -1;      // MJCF hinge or slide joint
  int qpos_adr = -1;      // address in qpos
  double closed = 0;      // joint value at fraction 0 (rad or m)
  double open = 0;        // joint value at fraction 1 (rad or m); sign gives the open direction
};

struct SceneObject {
  std::string name;       // snake_case, e.g. "blue_mug"
  std::string category;   // e.g. "cube", "cabinet"
  std::string colour;     // e.g. "yellow"
  std::string description;  // optional free text for the object list
  int body_id = -1;       // root body; it and its descendants form the object
  std::vector<int> body_ids;  // the root and every descendant body
  bool movable = false;   // true when the root body has a free joint
  int free_qpos_adr = -1; // qpos address of the free joint, or -1
  std::array<double, 3> half_extents{};  // half sizes of the object's geoms' box in the root frame (m)
  std::vector<Part> parts;
  std::vector<Articulation> articulations;  // the first is the object's default articulation
};

// What a point name resolves to: a site or a body position in mjData.
struct PointRef {
  enum class Kind { kSite, kBody } kind = Kind::kSite;
  int id = -1;
  int object = -1;        // index into Scene::objects(), or -1 for the robot's palm
  const Part* part = nullptr;  // the part, when the name is a part
};

class Scene {
 public:
  // Loads a package by name (a folder under scenes/ of the source tree, or of $REPLAN_SCENES)
  // or by the path of its folder or its catalogue file. Throws InputError.
  static std::unique_ptr<Scene> Load(const std::string& name_or_path);

  // The bare names Load finds: every folder holding a catalogue in the scene folders searched
  // ($REPLAN_SCENES, then the source tree's scenes/), sorted, each once.
  static std::vector<std::string> PackageNames();

  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const std::string& name() const { return name_; }
  const std::string& catalogue_path() const { return catalogue_path_; }
  const mjModel* model() const { return model_; }
  const Robot& robot() const { return robot_; }
  const std::vector<SceneObject>& objects() const { return objects_; }

  // The fixed third-person camera the perceiver sees and the wrist camera.
  const std::string& scene_camera() const { return scene_camera_; }
  const std::string& wrist_camera() const { return wrist_camera_; }

  // Lookups by agent-facing name; nullptr / nullopt when unknown.
  const SceneObject* FindObject(const std::string& name) const;
  std::optional<PointRef> FindPoint(const std::string& name) const;  // "palm", objects, parts
  // An articulation by its full name, or by its object's name (the object's default one).
  const Articulation* FindArticulation(const std::string& name) const;

  // All valid names, for error messages and prompts.
  std::vector<std::string> ObjectNames() const;
  std::vector<std::string> PointNames() const;
  std::vector<std::string> ArticulationNames() const;  // full names and articulated objects' names

  // Index of the object that owns a body, or -1 (robot, world, unnamed clutter).
  int ObjectOfBody(int body_id) const;
  // For each body id: the owning object's name, or "" (used by segmentation).
  const std::vector<std::string>& BodyObjectNames() const { return body_object_names_; }

  // World position of a point in `d` (needs mj_kinematics/mj_forward level data).
  std::array<double, 3> PointPosition(const mjData* d, const PointRef& p) const;

 private:
  Scene() = default;
  friend class SceneLoader;

  std::string name_;
  std::string catalogue_path_;
  mjModel* model_ = nullptr;
  Robot robot_;
  std::vector<SceneObject> objects_;
  std::vector<int> body_object_;            // body id -> object index or -1
  std::vector<std::string> body_object_names_;
  std::string scene_camera_;
  std::string wrist_camera_;
};

}  // namespace replan
