#pragma once
// Building a replay from what the engine computed: the scene's geometry once, then each step's
// body and object poses read from the world pool (nothing is simulated again).
// The JSON layout is docs/replay-format.md.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "engine/world_pool.hpp"

namespace ogmp::viewer {

inline constexpr const char* kReplayFormat = "ogmp-replay";
inline constexpr int kReplayFormatVersion = 1;

// {"robot", "object", "terrain"}: the geometry of the pool's scene (scene_geometry.hpp).
nlohmann::json scene_json(const engine::WorldPool& pool);

// Env `env`'s poses now: {"links": [[x, y, z, qw, qx, qy, qz] per robot body], "object":
// [x, y, z, qw, qx, qy, qz] or null}.
nlohmann::json frame_poses(const engine::WorldPool& pool, int env);

// The target region: a disc of `radius` around `centre` on the ground.
nlohmann::json target_json(const Eigen::Vector2f& centre, double radius);

}  // namespace ogmp::viewer
