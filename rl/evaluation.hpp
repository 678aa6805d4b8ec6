#pragma once
// Policy evaluation: run each env's first episode with deterministic actions and report
// episode figures and the oracle's mode-transition counts (paper Fig. 5: every step's
// (mode before -> mode after) pair, self-transitions included, normalised over all of them).
#include <functional>
#include <string>
#include <vector>

#include "rl/policy.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

struct EpisodeRecord {
  int env = 0;
  int length = 0;
  double ret = 0;
  std::vector<double> metrics;  // spec().episode_metrics order
};

struct EvalResult {
  std::vector<EpisodeRecord> episodes;  // in env order
  std::vector<std::string> metric_names;
  std::vector<double> metric_means;
  double mean_return = 0, mean_length = 0;
  std::vector<std::string> modes;
  Eigen::MatrixXd transition_counts;  // M x M, row = from, col = to
  Eigen::MatrixXd transition_probabilities() const;
  double metric(const std::string& name) const;  // mean of a named metric; throws if unknown
};

// Called after every step with the batch and which envs are still in their first episode.
using StepObserver = std::function<void(const StepBatch&, const Mask& counted)>;

// The env is reset with `seed` and switched to evaluation mode; all of its envs are evaluated.
EvalResult evaluate(VecEnv& env, Policy& policy, uint64_t seed, const StepObserver& observer = {});

}  // namespace ogmp::rl
