#include "engine/scene.hpp"

#include <cmath>

#include "common/config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/urdf_import.hpp"

namespace ogmp::engine {
namespace {

std::filesystem::path object_toml_path(const std::string& name_or_toml) {
  const std::filesystem::path p(name_or_toml);
  if (p.extension() == ".toml") return p;
  return asset_dir() / "objects" / (name_or_toml + ".toml");
}

Config open(const std::filesystem::path& path, const std::string& what) {
  if (!std::filesystem::is_regular_file(path)) {
    throw Error(what + ": no such file '" + path.string() + "'");
  }
  return Config::from_file(path);
}

}  // namespace

std::shared_ptr<const ObjectSpec> load_object(const std::string& name_or_toml) {
  const std::filesystem::path path = object_toml_path(name_or_toml);
  const Config config = open(path, "object '" + name_or_toml + "'");
  auto object = std::make_shared<ObjectSpec>();
  object->name = path.stem().string();
  object->urdf = import_urdf(path.parent_path() / config.string("urdf"));
  if (object->urdf.bodies.size() != 1) {
    throw Error(object->urdf.file + ": an object must be one rigid body (no movable joints)");
  }
  if (object->urdf.bodies[0].shapes.empty()) {
    throw Error(object->urdf.file + ": an object needs a <collision> shape");
  }
  object->friction = config.real("friction", 0.0);
  object->restitution = config.real("restitution", 0.0, 1.0);
  if (config.has("rolling_friction"))
    object->rolling_friction = config.real("rolling_friction", 0.0);
  if (config.has("drag_coefficient"))
    object->drag_coefficient = config.real("drag_coefficient", 0.0);
  const std::vector<double> p = config.reals("default_position");
  if (p.size() != 3) throw Error(path.string() + ": 'default_position' must be [x, y, z]");
  object->default_position = Eigen::Vector3d(p[0], p[1], p[2]);
  return object;
}

TerrainSpec load_terrain(const std::string& name_or_toml) {
  const std::filesystem::path path = object_toml_path(name_or_toml);
  const Config config = open(path, "terrain '" + name_or_toml + "'");
  TerrainSpec t;
  t.name = path.stem().string();
  const std::string type = config.choice("type", {"plane", "slope"});
  t.type = type == "plane" ? TerrainType::kPlane : TerrainType::kSlope;
  t.friction = config.real("friction", 0.0);
  t.restitution = config.real("restitution", 0.0, 1.0);
  if (t.type == TerrainType::kSlope) {
    t.slope_angle = config.real("slope_angle_deg", 0.1, 45.0) * M_PI / 180.0;
    t.slope_start = config.real("slope_start", 0.0);
    t.slope_length = config.real("slope_length", 0.1);
    t.slope_width = config.real("slope_width", 0.1);
    t.plateau_length = config.real("plateau_length", 0.0);
  }
  return t;
}

SceneSpec make_scene(const std::string& robot, const std::string& object,
                     const std::string& terrain) {
  SceneSpec scene;
  scene.robot = load_robot(robot);
  if (!object.empty() && object != "none") scene.object = load_object(object);
  scene.terrain = load_terrain(terrain);
  return scene;
}

}  // namespace ogmp::engine
