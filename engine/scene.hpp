#pragma once
// What one env contains: a robot, at most one object (ball or box), a terrain, and the physics
// settings. Built once (from assets/), shared read-only by every world of a pool.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "engine/contact_solver_kind.hpp"
#include "engine/robot_model.hpp"
#include "engine/urdf_model.hpp"

namespace ogmp::engine {

// A free rigid object from assets/objects/<name>.toml + the one-link URDF it names.
struct ObjectSpec {
  std::string name;
  UrdfModel urdf;       // bodies[0] holds mass, inertia and shapes
  double friction = 0;  // Bullet combines with the other body's (average)
  double restitution = 0;
  double drag_coefficient = 0;  // F = -c v|v| per horizontal axis, every substep
  // Rolling resistance coefficient C_rr (sphere objects only): while the object touches the
  // terrain, a torque C_rr m |g| r opposes its rolling, so a rolling ball decelerates at
  // C_rr |g| / (1 + I / (m r^2)) and comes to rest (drag alone only slows it as 1/t).
  double rolling_resistance = 0;
  double radius = 0;  // the sphere's, where the object is one (0 otherwise)
  Eigen::Vector3d default_position = Eigen::Vector3d::Zero();  // world, where reset puts it
};

enum class TerrainType { kPlane, kSlope };

// The ground: an infinite plane at z = 0, optionally with a ramp rising along +x from
// `slope_start` at `slope_angle` for `slope_length` (along the incline), then a plateau.
struct TerrainSpec {
  std::string name;
  TerrainType type = TerrainType::kPlane;
  double friction = 0;  // assets/objects/<terrain>.toml (docs/reference-settings.md)
  double restitution = 0;
  double slope_angle = 0;     // rad
  double slope_start = 0;     // m along +x where the incline begins
  double slope_length = 0;    // m along the incline
  double slope_width = 0;     // m across (y)
  double plateau_length = 0;  // m of flat top after the incline
};

struct SceneSpec {
  std::shared_ptr<const RobotModel> robot;
  std::shared_ptr<const ObjectSpec> object;  // null: no object
  TerrainSpec terrain;
  // The physics clock has no default here: the tasks set it from their TOML ([env] physics_dt
  // and decimation, assets/tasks/loco_manipulation.toml), pools outside a task from the same
  // file (tasks::at_physics_clock; tests/support/scenes.hpp). WorldPool refuses it unset.
  double physics_dt = 0;  // s per substep
  int decimation = 0;     // substeps per env step
  int solver_iterations = 10;
  // Bullet drops a manifold point from the solver when it is farther apart than this (m); its
  // default keeps every point up to the contact-breaking distance. Unset: Bullet's default.
  // Only benchmarks change it (`ogmp bench mujoco --contact-threshold`): it changes the physics.
  std::optional<double> contact_processing_threshold;
  // How contact rows get their Jacobian and response (engine/contact_solver.hpp).
  ContactSolverKind contact_solver = ContactSolverKind::kBullet;
  // Contact reduction: SharedResponseSolver's only (WorldPool refuses it with Bullet's solver);
  // off by default.
  SharedSolverOptions shared_solver;
  // Apply the robot file's body damping (RobotModel::link_linear_damping, _angular). Off unless
  // asked: the tasks set it from `env.link_damping`; tests and benchmarks keep the bare dynamics.
  bool link_damping = false;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
  bool fixed_base = false;        // pin the robot's base (test rigs, pendulums)
  double joint_offset_range = 0;  // reset: q0 = default + U(-r, r) per joint (rad)
  // A world beyond these is declared unstable, reset and counted (see WorldPool).
  double max_position = 1e3;      // m, any coordinate of base or object
  double max_linear_speed = 100;  // m/s, base or object
  double max_joint_speed = 1e3;   // rad/s
};

std::shared_ptr<const ObjectSpec> load_object(const std::string& name_or_toml);
TerrainSpec load_terrain(const std::string& name_or_toml);

// assets/robots/<robot>.toml, assets/objects/<object>.toml ("" or "none": no object) and
// assets/objects/<terrain>.toml.
SceneSpec make_scene(const std::string& robot, const std::string& object = "",
                     const std::string& terrain = "flat_ground");

}  // namespace ogmp::engine
