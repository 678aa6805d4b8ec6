#pragma once
// Reads the learner's sections of a task config: [policy] (with [learner]'s products), [ppo]
// and [train].
#include "common/config.hpp"
#include "rl/actor_critic.hpp"
#include "rl/ppo.hpp"
#include "rl/runner.hpp"

namespace ogmp::app {

struct TrainSettings {
  int iterations = 0;
  int threads = 0;
  int checkpoint_every = 0;
  double rank_timeout_s = 0;  // data-parallel runs: the longest wait for another rank
};

rl::ActorCriticSpec policy_spec_from(const Config& c, int obs_dim, int action_dim);
rl::PpoConfig ppo_config_from(const Config& c);
rl::RunnerConfig runner_config_from(const Config& c);
TrainSettings train_settings_from(const Config& c);

}  // namespace ogmp::app
