#pragma once
// One episode of a trained policy (inference only, no oracle in the policy), its states
// recorded step by step for replay: what `ogmp play` runs.
#include <nlohmann/json.hpp>
#include <string>

namespace ogmp::app {

struct PlayedEpisode {
  std::string task;
  int steps = 0;
  double seconds = 0;
  double ret = 0;
  bool terminated = false;  // false: the time limit
  // task, robot, checkpoint, seed, dt, modes, state_names, frames (t, mode_from, mode_to,
  // state), episode_metrics, return.
  nlohmann::json record;
};

// The checkpoint's stored config, read against its task's defaults so the schema still
// applies; one env, reset with `seed`.
PlayedEpisode play_episode(const std::string& checkpoint, long long seed);

}  // namespace ogmp::app
