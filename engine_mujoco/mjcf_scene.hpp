#pragma once
// The MJCF of one env for evaluation in MuJoCo: a robot's model (bench/mujoco/<robot>.xml,
// written from the same facts as its URDF + TOML) with everything but the robot taken out of
// its world body, and the scene's ground and object put in, contacts as the Bullet pool has
// them (engine/bullet_world.cpp): robot–ground, robot–object and object–ground only (no
// self-collision), each pair with Bullet's combined friction and restitution (the average of
// the two materials, engine/bullet_globals.cpp), and contacts within 5 mm reported so that the
// contact flags count what Bullet's manifolds count.
//
// Names in the result: the ground geom "ogmp_ground", the object body and its free joint
// "ogmp_object", its geoms "ogmp_object_<k>", robot geoms keep theirs (unnamed ones become
// "ogmp_robot_<k>").
#include <filesystem>
#include <string>

#include "engine/scene.hpp"

namespace ogmp::engine_mujoco {

inline constexpr const char* kGroundGeom = "ogmp_ground";
inline constexpr const char* kObjectBody = "ogmp_object";
// What counts as touching: the distance below which Bullet's manifold points count
// (engine/bullet_world.cpp, kTouchDistance).
inline constexpr double kTouchDistance = 0.005;

// The robot's MJCF of this checkout (bench/mujoco/<robot>.xml, the bench's models), whether or
// not it exists.
std::filesystem::path robot_mjcf_path(const std::string& robot);

// The scene's MJCF text, its timestep the scene's physics_dt and its gravity the scene's. Throws
// ogmp::Error naming the file and what is wrong: no such file, not XML, no robot body (one
// holding the robot's first joint), a terrain other than a plane, an object shape MuJoCo is not
// given here (meshes).
std::string mjcf_scene(const std::filesystem::path& robot_mjcf, const engine::SceneSpec& scene);

// MuJoCo's damping ratio for a contact whose restitution coefficient is e (a damped spring's
// bounce: e = exp(-zeta pi / sqrt(1 - zeta^2))); e = 0 gives 1 (critical, MuJoCo's default).
double damping_ratio_for_restitution(double e);

}  // namespace ogmp::engine_mujoco
