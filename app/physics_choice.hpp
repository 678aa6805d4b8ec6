#pragma once
// Which engine steps a loco-manipulation evaluation's worlds (`ogmp eval --physics P`): "bullet",
// the engine the policies train on, or "mujoco" (engine_mujoco/, where ogmp was built with
// libmujoco-dev), for sim-to-sim checks. Training and checkpoints are Bullet's only.
#include <memory>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::app {

inline constexpr const char* kDefaultPhysics = "bullet";

// The names --physics takes in this build (bullet first).
std::vector<std::string> known_physics();
// Throws ogmp::Error naming the known engines for an unknown name, and what to install for one
// this build lacks.
void check_physics(const std::string& physics);
// "Bullet 3.24", "MuJoCo 2.2.2": what steps the worlds, for the report's header line.
std::string physics_description(const std::string& physics);
// tasks::make_env with the worlds of `physics` (bullet: tasks::make_env itself).
std::unique_ptr<rl::VecEnv> make_env_on(const Config& config, const std::string& physics,
                                        int num_envs);

}  // namespace ogmp::app
