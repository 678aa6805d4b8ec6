#pragma once
// The robot, object and terrain readers on a file's parsed contents, without reading the file:
// load_robot, load_object and load_terrain read their file and call these; the fuzz harness
// (fuzz/assets_fuzz.cpp) gives them text. `file` is named in messages and locates the URDF.
#include <filesystem>
#include <memory>
#include <string>

#include "common/config.hpp"
#include "engine/robot_model.hpp"
#include "engine/scene.hpp"

namespace ogmp::engine {

std::shared_ptr<const RobotModel> robot_from_config(const Config& config,
                                                    const std::filesystem::path& file,
                                                    const std::string& actuator_profile);
std::shared_ptr<const ObjectSpec> object_from_config(const Config& config,
                                                     const std::filesystem::path& file);
TerrainSpec terrain_from_config(const Config& config, const std::filesystem::path& file);

}  // namespace ogmp::engine
