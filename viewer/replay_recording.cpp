#include "viewer/replay_recording.hpp"

#include <vector>

#include "viewer/scene_geometry.hpp"

namespace ogmp::viewer {

using nlohmann::json;

json scene_json(const engine::WorldPool& pool) {
  const engine::SceneSpec& scene = pool.scene();
  return {{"robot", robot_geometry(*scene.robot)},
          {"object", object_geometry(scene.object.get())},
          {"terrain", terrain_geometry(scene.terrain, pool)}};
}

json frame_poses(const engine::WorldPool& pool, int env) {
  std::vector<engine::FramePose> bodies;
  pool.body_poses(env, bodies);
  json links = json::array();
  for (const auto& p : bodies) {
    links.push_back({p.position.x(), p.position.y(), p.position.z(), p.quat[0], p.quat[1],
                     p.quat[2], p.quat[3]});
  }
  json object = nullptr;
  if (pool.scene().object) {
    const auto& s = pool.state();
    object = {s.object_pos(env, 0),  s.object_pos(env, 1),  s.object_pos(env, 2),
              s.object_quat(env, 0), s.object_quat(env, 1), s.object_quat(env, 2),
              s.object_quat(env, 3)};
  }
  return {{"links", links}, {"object", object}};
}

json target_json(const Eigen::Vector2f& centre, double radius) {
  return {{"position", {centre.x(), centre.y()}}, {"radius", radius}};
}

}  // namespace ogmp::viewer
