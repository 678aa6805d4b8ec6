#include "engine/scene.hpp"

#include <cmath>

#include "common/config.hpp"
#include "common/config_keys.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/asset_files.hpp"
#include "engine/urdf_import.hpp"

namespace ogmp::engine {
namespace {

std::filesystem::path object_toml_path(const std::string& name_or_toml) {
  const std::filesystem::path p(name_or_toml);
  if (p.extension() == ".toml") return p;
  return asset_dir() / "objects" / (name_or_toml + ".toml");
}

// Lengths in the object and terrain files: at most 1 km (a scene is metres across; larger
// values are typos, and beyond float's range they would become inf in the world pool).
constexpr double kMaxLength = 1000.0;
constexpr double kMaxFriction = 100.0;  // Bullet's coefficients; real materials are below 2

Config open(const std::filesystem::path& path, const std::string& what) {
  if (!std::filesystem::is_regular_file(path)) {
    throw Error(what + ": no such file '" + path.string() + "'");
  }
  return Config::from_file(path);
}

}  // namespace

std::shared_ptr<const ObjectSpec> load_object(const std::string& name_or_toml) {
  const std::filesystem::path path = object_toml_path(name_or_toml);
  return object_from_config(open(path, "object '" + name_or_toml + "'"), path);
}

std::shared_ptr<const ObjectSpec> object_from_config(const Config& config,
                                                     const std::filesystem::path& path) {
  check_keys(config, path.string(), "", {"urdf", "friction", "restitution", "default_position"},
             {"rolling_resistance", "drag_coefficient"});
  auto object = std::make_shared<ObjectSpec>();
  object->name = path.stem().string();
  object->urdf = import_urdf(path.parent_path() / config.string("urdf"));
  if (object->urdf.bodies.size() != 1) {
    throw Error(object->urdf.file + ": an object must be one rigid body (no movable joints)");
  }
  if (object->urdf.bodies[0].shapes.empty()) {
    throw Error(object->urdf.file + ": an object needs a <collision> shape");
  }
  object->friction = config.real("friction", 0.0, kMaxFriction);
  object->restitution = config.real("restitution", 0.0, 1.0);
  if (object->urdf.bodies[0].shapes.size() == 1 &&
      object->urdf.bodies[0].shapes[0].type == ShapeType::kSphere)
    object->radius = object->urdf.bodies[0].shapes[0].radius;
  if (config.has("rolling_resistance")) {
    object->rolling_resistance = config.real("rolling_resistance", 0.0, 1.0);
    if (object->rolling_resistance > 0 && object->radius <= 0) {
      throw Error(path.string() +
                  ": 'rolling_resistance' needs an object whose one collision "
                  "shape is a sphere (" +
                  object->urdf.file + ")");
    }
  }
  if (config.has("drag_coefficient"))
    object->drag_coefficient = config.real("drag_coefficient", 0.0, 1000.0);
  const std::vector<double> p = config.reals("default_position");
  if (p.size() != 3) throw Error(path.string() + ": 'default_position' must be [x, y, z]");
  for (double x : p) {
    if (std::abs(x) > kMaxLength) {
      throw Error(path.string() + ": 'default_position' = [" + std::to_string(p[0]) + ", " +
                  std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                  "] must lie within 1000 m of the origin in each axis");
    }
  }
  object->default_position = Eigen::Vector3d(p[0], p[1], p[2]);
  return object;
}

TerrainSpec load_terrain(const std::string& name_or_toml) {
  const std::filesystem::path path = object_toml_path(name_or_toml);
  return terrain_from_config(open(path, "terrain '" + name_or_toml + "'"), path);
}

TerrainSpec terrain_from_config(const Config& config, const std::filesystem::path& path) {
  TerrainSpec t;
  t.name = path.stem().string();
  if (!config.has("type")) throw Error(path.string() + ": missing key 'type'");
  const std::string type = config.choice("type", {"plane", "slope"});
  t.type = type == "plane" ? TerrainType::kPlane : TerrainType::kSlope;
  // A plane has no slope keys: one given there would be ignored.
  if (t.type == TerrainType::kPlane) {
    check_keys(config, path.string(), "", {"type", "friction", "restitution"});
  } else {
    check_keys(config, path.string(), "",
               {"type", "friction", "restitution", "slope_angle_deg", "slope_start", "slope_length",
                "slope_width", "plateau_length"});
  }
  t.friction = config.real("friction", 0.0, kMaxFriction);
  t.restitution = config.real("restitution", 0.0, 1.0);
  if (t.type == TerrainType::kSlope) {
    t.slope_angle = config.real("slope_angle_deg", 0.1, 45.0) * M_PI / 180.0;
    t.slope_start = config.real("slope_start", 0.0, kMaxLength);
    t.slope_length = config.real("slope_length", 0.1, kMaxLength);
    t.slope_width = config.real("slope_width", 0.1, kMaxLength);
    t.plateau_length = config.real("plateau_length", 0.0, kMaxLength);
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
