#pragma once
// Scenes for tests at the physics clock the tasks train at. engine::SceneSpec has no clock of
// its own (its default would compete with the TOML's), so a test pool takes it from the file
// that holds it: assets/tasks/loco_manipulation.toml, [env] physics_dt and decimation.
#include <string>

#include "common/config.hpp"
#include "common/files.hpp"
#include "engine/scene.hpp"

namespace ogmp::test {

inline engine::SceneSpec at_task_clock(engine::SceneSpec scene) {
  static const Config tasks = Config::from_file(asset_dir() / "tasks" / "loco_manipulation.toml");
  scene.physics_dt = tasks.real("env.physics_dt");
  scene.decimation = static_cast<int>(tasks.integer("env.decimation"));
  return scene;
}

// engine::make_scene at that clock.
inline engine::SceneSpec task_scene(const std::string& robot, const std::string& object = "",
                                    const std::string& terrain = "flat_ground") {
  return at_task_clock(engine::make_scene(robot, object, terrain));
}

}  // namespace ogmp::test
