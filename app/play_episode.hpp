#pragma once
// One episode of a policy (inference only, no oracle in the policy), its states recorded step
// by step for replay: what `ogmp play` runs, for a checkpoint or an external policy alike.
#include <nlohmann/json.hpp>
#include <string>

#include "common/config.hpp"
#include "rl/inference_policy.hpp"

namespace ogmp::app {

struct PlayedEpisode {
  std::string task;
  int steps = 0;
  double seconds = 0;
  double ret = 0;
  bool terminated = false;  // false: the time limit
  // task, robot, seed, dt, modes, state_names, frames (t, mode_from, mode_to, mode, state,
  // action; loco-manipulation: joint_target, joint_velocity, joint_torque and joint_at_limit,
  // named by joint_names),
  // episode_metrics, return, outcome; where the replay viewer is built and the task has a 3-D
  // scene, also the replay format, the scene's geometry, the target and every step's poses
  // (docs/replay-format.md). The caller adds where the policy came from.
  nlohmann::json record;
};

// Whether the replay viewer was built (zlib), so that play_episode records 3-D scenes.
bool replay_scenes_available();

// Plays one evaluation episode of `config`'s task (one env, reset with `seed`). With
// `need_scene`, a task or build that cannot record the 3-D scene is refused before playing.
PlayedEpisode play_episode(const Config& config, rl::InferencePolicy& policy, long long seed,
                           bool need_scene);

}  // namespace ogmp::app
