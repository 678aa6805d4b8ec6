#pragma once
// The scene a benchmark times: a robot and an object on flat ground at the physics clock the
// loco-manipulation tasks train at (soccer-kick's [env] physics_dt and decimation, from
// assets/tasks/loco_manipulation.toml), so the numbers are those of training's physics.
#include <string>

#include "engine/scene.hpp"
#include "tasks/loco_manipulation/loco_manipulation_settings.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::bench {

inline engine::SceneSpec bench_scene(const std::string& robot, const std::string& object) {
  return tasks::at_physics_clock(engine::make_scene(robot, object),
                                 tasks::load_task_config("soccer-kick"));
}

}  // namespace ogmp::bench
