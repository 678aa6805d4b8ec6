#pragma once
// The on-policy training loop: collect T steps from every env, compute advantages, run PPO.
// Owns the model, optimiser, observation normaliser, rollout buffer and action-noise streams,
// and saves/loads all of them (plus the env's state) so a resumed run continues bit-exactly.
// Three jobs in three places, as in rsl_rl: the loop (collect, iterate), the algorithm's side of
// a step (act: sample actions; store_step: time-out bootstrap, dones, memory resets) and the
// episode bookkeeping of the logs (rl/episode_statistics.hpp).
//
// Data parallelism (`mpirun -np R ogmp train`): each rank's runner steps its own envs (its
// VecEnv holds envs [first, first + N) of the run, drawing their random streams by global env
// index) and all ranks' runners run one PPO: the normaliser's statistics, the advantages' mean
// and spread, every minibatch's gradient and losses and the logs' episode figures are reduced
// over the ranks in block order (rl/env_blocks.hpp), so R ranks of N envs compute bit for bit
// what one process of R * N envs does. Checkpoints hold the whole run (rank 0 writes them);
// any rank count with the same total resumes from them.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "common/communicator.hpp"
#include "common/rng.hpp"
#include "rl/actor_critic.hpp"
#include "rl/episode_statistics.hpp"
#include "rl/normalizer.hpp"
#include "rl/ppo.hpp"
#include "rl/rollout_buffer.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

// No defaults here: the task TOMLs' [train] section holds them (app::runner_config_from).
struct RunnerConfig {
  int steps_per_env = 0;
  uint64_t seed = 0;
  bool empirical_normalization = false;
  int inference_chunk = 0;  // envs per thread task during rollouts and per reduction block
                            // (fixed for determinism; a rank holds a multiple of it)
  int episode_window = 0;   // finished episodes averaged in the logs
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
  std::vector<double> rank_steps_per_s;  // data-parallel runs: each rank's own env steps / s
};

class Runner {
 public:
  // `comm`: the ranks of a data-parallel run (nullptr: this process alone); env holds this
  // rank's share of the envs, in rank order.
  Runner(VecEnv& env, const ActorCriticSpec& model_spec, const PpoConfig& ppo,
         const RunnerConfig& cfg, Communicator* comm = nullptr);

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

  const EnvBlocks& blocks() const { return blocks_; }

  // Everything needed for exact resume; `config_toml` is stored for reference. Collective in a
  // data-parallel run: rank 0 gathers the whole run's state and writes the file; on load, rank 0
  // reads it and every rank takes its envs' share.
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
  void update_normalizer(const Eigen::MatrixXf& obs);
  // Ends the job where the ranks' parameters differ (a rank built or running differently).
  void check_ranks_agree();

  VecEnv& env_;
  RunnerConfig cfg_;
  SingleProcess single_;
  Communicator& comm_;
  std::vector<int> rank_envs_;  // every rank's env count, rank order
  EnvBlocks blocks_;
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
