#pragma once
// Names -> tasks. Each task's defaults (and schema) are assets/tasks/<name>.toml.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "rl/vec_env.hpp"
#ifdef OGMP_HAVE_ENGINE
#include "engine/physics_pool.hpp"
#endif

namespace ogmp::tasks {

std::vector<std::string> known_tasks();
// assets/tasks/<task>.toml; throws naming the known tasks if `task` is not one of them.
std::filesystem::path task_defaults_path(const std::string& task);
// Loads a task's defaults.
Config load_task_config(const std::string& task);
// Builds the VecEnv the config describes; num_envs > 0 overrides env.num_envs (evaluation, or a
// rank's share); first_env is the global index of its env 0 (a rank's first env).
std::unique_ptr<rl::VecEnv> make_env(const Config& config, int num_envs = 0, int first_env = 0);
#ifdef OGMP_HAVE_ENGINE
// The same with the loco-manipulation worlds stepped by the pools `physics` builds (empty: the
// Bullet WorldPool, as above); a task without worlds (reach-avoid) is refused.
std::unique_ptr<rl::VecEnv> make_env(const Config& config,
                                     const engine::PhysicsPoolFactory& physics, int num_envs,
                                     int first_env = 0);
#endif

}  // namespace ogmp::tasks
