#pragma once
// The static half of a replay: what every robot body, the object and the terrain look like,
// as JSON the viewer page draws (docs/replay-format.md, "geometry").
//
// Robot bodies are drawn from the URDF's collision geometry (box, cylinder, sphere; meshes as
// their simplified convex hull, triangulated here). A body the URDF gives no geometry is drawn
// as a "bone": a thin cylinder from its frame to each child's joint, so every link shows.
#include <nlohmann/json.hpp>

#include "engine/robot_model.hpp"
#include "engine/scene.hpp"
#include "engine/world_pool.hpp"

namespace ogmp::viewer {

// {"name", "bodies": [{"name", "links", "shapes": [...]}]}, one entry per UrdfModel body.
nlohmann::json robot_geometry(const engine::RobotModel& robot);
// {"name", "shapes": [...]} of the object's only body; null if the scene has none.
nlohmann::json object_geometry(const engine::ObjectSpec* object);
// {"name", "type": "plane" | "slope", "pieces": [...]}: the terrain pieces the engine collides
// with (the ground plane, the ramp and plateau boxes), with their world poses.
nlohmann::json terrain_geometry(const engine::TerrainSpec& terrain, const engine::WorldPool& pool);

// A pose as {"position": [x, y, z], "quat": [w, x, y, z]}.
nlohmann::json pose_json(const engine::FramePose& pose);

}  // namespace ogmp::viewer
