#pragma once
// Reading a replay recording back (`ogmp view`): the JSON is parsed and checked before anything
// is drawn, so a truncated file, another program's JSON or another robot's recording is
// reported with the file and what is wrong, never drawn half.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace ogmp::viewer {

// Parses and checks `path` (check_replay); throws ogmp::Error naming the file.
nlohmann::json load_replay(const std::filesystem::path& path);

// Checks that `replay` holds what the viewer draws: the format tag, the scene geometry, at
// least one frame, and in every frame one pose per robot body. `source` names it in errors.
void check_replay(const nlohmann::json& replay, const std::string& source);

// Throws ogmp::Error if the recording's robot is not `robot` (an empty `robot`: no check).
void check_replay_robot(const nlohmann::json& replay, const std::string& robot,
                        const std::string& source);

}  // namespace ogmp::viewer
