#pragma once
// URDF -> UrdfModel: validation (urdf_validate), parsing (urdfdom), fixed-joint merging,
// inertia diagonalisation and collision-shape conversion (meshes to convex hulls).
#include <filesystem>
#include <string>

#include "engine/urdf_model.hpp"

namespace ogmp::engine {

// Throws ogmp::Error naming the file and element for every bad input (see urdf_validate.hpp).
UrdfModel import_urdf(const std::filesystem::path& file);
// The same from text; `file` names it in messages and anchors relative mesh paths.
UrdfModel import_urdf_string(const std::string& xml, const std::filesystem::path& file);

}  // namespace ogmp::engine
