#pragma once
// The on-policy training loop: collect T steps from every env, compute advantages, run PPO.
// Owns the model, optimiser, observation normaliser, rollout buffer and action-noise streams,
// and saves/loads all of them (plus the env's state) so a resumed run continues bit-exactly.
// Three jobs in three places, as in rsl_rl: the loop (collect, iterate), the algorithm's side of
// a step (act: sample actions; store_step: time-out bootstrap, dones, memory resets) and the
// episode bookkeeping of the logs (rl/episode_statistics.hpp).
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "common/rng.hpp"
#include "rl/actor_critic.hpp"
#include "rl/episode_statistics.hpp"
#include "rl/normalizer.hpp"
#include "rl/ppo.hpp"
#include "rl/rollout_buffer.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

struct RunnerConfig {
  int steps_per_env = 24;
  uint64_t seed = 1;
  bool empirical_normalization = true;
  int inference_chunk = 256;  // envs per thread task during rollouts (fixed for determinism)
  int episode_window = 200;   // finished episodes averaged in the logs (rsl_rl keeps 100)
};

struct IterationLog {
  int iteration = 0;  // 1-based count of finished iterations
  long long env_steps = 0;
  double steps_per_s = 0;
  double mean_return = 0, mean_length = 0;  // over the episode window
  int episodes_finished = 0;                // during this iteration
  std::vector<double> episode_metrics;      // window means, spec().episode_metrics order
  std::vector<double> reward_terms;  // per-step means this iteration, spec().reward_terms order
  UpdateStats update;
  double seconds_env = 0, seconds_inference = 0, seconds_learner = 0, seconds_total = 0;
  double seconds_physics = 0, seconds_task = 0;  // the env's own split of seconds_env
};

class Runner {
 public:
  Runner(VecEnv& env, const ActorCriticSpec& model_spec, const PpoConfig& ppo,
         const RunnerConfig& cfg);

  // One iteration: rollout, GAE, PPO update.
  IterationLog iterate();

  int iteration() const { return iteration_; }
  long long env_steps() const { return env_steps_; }
  ActorCritic& model() { return model_; }
  const Normalizer& normalizer() const { return normalizer_; }
  Ppo& ppo() { return ppo_; }
  const RolloutBuffer& buffer() const { return buffer_; }  // the last rollout
  const Eigen::MatrixXf& actor_state() const { return actor_state_; }
  const Eigen::MatrixXf& critic_state() const { return critic_state_; }

  // Everything needed for exact resume; `config_toml` is stored for reference.
  void save(const std::filesystem::path& file, const std::string& config_toml);
  // Returns "" when the run continues exactly as if it had not stopped; else the env could not
  // restore its episodes (VecEnv::load_state) and the text says why, for a warning: the envs
  // then start new episodes, with zero memory and empty running returns.
  std::string load(const std::filesystem::path& file);

 private:
  void collect();
  void act(const Eigen::MatrixXf& obs_norm, int t);
  void store_step(const StepBatch& b, int t);
  void bootstrap_values();

  VecEnv& env_;
  RunnerConfig cfg_;
  ActorCritic model_;
  Ppo ppo_;
  Normalizer normalizer_;
  RolloutBuffer buffer_;
  std::vector<Rng> action_rng_;
  Eigen::MatrixXf obs_norm_, actions_;
  // Recurrent policies: each env's memory state carried between steps (S x N), zeroed where an
  // episode ended; empty for feedforward policies.
  Eigen::MatrixXf actor_state_, critic_state_;
  std::vector<ActorCritic::Workspace> workspaces_;
  EpisodeStatistics episodes_;
  int iteration_ = 0;
  long long env_steps_ = 0;
  double seconds_env_ = 0, seconds_inference_ = 0;
};

}  // namespace ogmp::rl
