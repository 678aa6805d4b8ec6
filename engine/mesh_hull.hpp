#pragma once
// Collision meshes (STL, OBJ, anything assimp reads) become simplified convex hulls: Bullet's
// convex-vs-convex path is far cheaper than triangle meshes, and feet/shins are convex enough.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace ogmp::engine {

// Loads every vertex of `mesh` (scaled per axis), builds its convex hull and simplifies it to at
// most a few dozen vertices (btShapeHull). Throws ogmp::Error naming `mesh` and `context` if the
// file cannot be read or has no vertices.
std::vector<Eigen::Vector3d> load_convex_hull(const std::filesystem::path& mesh,
                                              const Eigen::Vector3d& scale,
                                              const std::string& context);

}  // namespace ogmp::engine
