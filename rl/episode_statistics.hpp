#pragma once
// The training logs' episode bookkeeping (rsl_rl's logger keeps it apart from the runner and the
// algorithm): each env's running return and length, the returns, lengths and metrics of the last
// `window` finished episodes, and the reward terms summed over one iteration's steps.
#include <Eigen/Core>
#include <deque>
#include <vector>

#include "rl/checkpoint.hpp"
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
  EpisodeStatistics(const EnvSpec& spec, int window);

  // Starts an iteration: its reward-term sums and finished-episode count start at zero.
  void begin_iteration();
  // After every env step: extends each env's episode and files the episodes that ended.
  void record(const StepBatch& b);
  // The iteration's figures; `steps` = env steps taken in it (N x T), for the per-step means.
  EpisodeSummary summary(long long steps) const;

  // The running episodes and the window, for an exact resume (checkpoint sections
  // running_return, running_length, episode_window).
  void save(Checkpoint& ck) const;
  void load(const Checkpoint& ck);
  // The envs started new episodes outside record() (a resume without their state).
  void forget_running_episodes();

 private:
  size_t num_metrics_;
  int window_;
  Eigen::VectorXd running_return_;
  Eigen::VectorXi running_length_;
  std::deque<double> window_return_, window_length_;
  std::deque<std::vector<double>> window_metrics_;
  std::vector<double> term_sums_;
  int episodes_this_iteration_ = 0;
};

}  // namespace ogmp::rl
