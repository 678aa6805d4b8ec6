#pragma once
// One self-contained HTML page that replays a recording in 3-D with three.js: the recording
// and three.js's modules are inlined (an import map of data: URLs), so the file opens offline,
// from file://, in any current browser. The page itself is viewer/page/replay.html.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "viewer/three_js.hpp"

namespace ogmp::viewer {

std::string replay_page(const nlohmann::json& replay, const ThreeJs& three);

// Loads three.js (load_three_js: a clear error if it is not installed) and writes the page.
void write_replay_page(const nlohmann::json& replay, const std::filesystem::path& out);

}  // namespace ogmp::viewer
