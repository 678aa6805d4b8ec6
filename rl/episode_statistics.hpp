#pragma once
// The training logs' episode bookkeeping (rsl_rl's logger keeps it apart from the runner and the
// algorithm): each env's running return and length, the returns, lengths and metrics of the last
// `window` finished episodes, and the reward terms summed over one iteration's steps.
//
// Data-parallel runs: each rank follows its own envs; summary() (on every rank) files the
// episodes all ranks finished in (step, global env) order and sums the reward terms block by
// block in order (rl/env_blocks.hpp), so every rank keeps the window one process would keep.
#include <Eigen/Core>
#include <deque>
#include <vector>

#include "common/communicator.hpp"
#include "rl/checkpoint.hpp"
#include "rl/env_blocks.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

// What one iteration's logs show of the episodes.
struct EpisodeSummary {
  double mean_return = 0, mean_length = 0;  // over the episode window
  int episodes_finished = 0;                // during the iteration
  std::vector<double> episode_metrics;      // window means, spec().episode_metrics order
  std::vector<double> reward_terms;  // per-step means over the iteration, spec().reward_terms order
};

class EpisodeStatistics {
 public:
  // `blocks` and `comm` default to one process holding spec.num_envs envs in one block.
  EpisodeStatistics(const EnvSpec& spec, int window, const EnvBlocks& blocks = {},
                    Communicator* comm = nullptr);

  // Starts an iteration: its reward-term sums and finished-episode count start at zero.
  void begin_iteration();
  // After every env step: extends each env's episode and notes the episodes that ended.
  void record(const StepBatch& b);
  // The iteration's figures; `steps` = env steps taken in it by all ranks (N x T), for the
  // per-step means. Collective: every rank calls it.
  EpisodeSummary summary(long long steps);

  // The running episodes and the window, for an exact resume (checkpoint sections
  // running_return, running_length, episode_window). One process only: the runner gathers the
  // running episodes of data-parallel runs itself (save_window, running_*()).
  void save(Checkpoint& ck);
  void load(const Checkpoint& ck);
  void save_window(Checkpoint& ck);  // collective
  void load_window(const Checkpoint& ck);
  Eigen::VectorXd& running_return() { return running_return_; }
  Eigen::VectorXi& running_length() { return running_length_; }
  // The envs started new episodes outside record() (a resume without their state).
  void forget_running_episodes();

 private:
  // Files the episodes noted since the last call (of every rank) into the window, in order.
  void file_finished_episodes();

  size_t num_metrics_;
  int window_;
  EnvBlocks blocks_;
  Communicator* comm_;
  Eigen::VectorXd running_return_;
  Eigen::VectorXi running_length_;
  std::deque<double> window_return_, window_length_;
  std::deque<std::vector<double>> window_metrics_;
  Eigen::MatrixXd term_sums_;  // per block (terms x local blocks)
  // Episodes ended since the last filing: step, return, length, metrics (flat).
  std::vector<double> finished_;
  int step_ = 0;  // steps recorded this iteration
  int episodes_this_iteration_ = 0;
};

}  // namespace ogmp::rl
