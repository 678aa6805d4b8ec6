#pragma once
// Policy evaluation: run each env's first episode with deterministic actions and report
// episode figures and the oracle's mode-transition counts (paper Fig. 5: every step's
// (mode before -> mode after) pair, self-transitions included, normalised over all of them).
#include <functional>
#include <string>
#include <vector>

#include "rl/controller.hpp"
#include "rl/policy.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

struct EpisodeRecord {
  int env = 0;
  int length = 0;
  double ret = 0;
  std::vector<double> metrics;  // spec().episode_metrics order
  // Per oracle mode, the step (0-based) at which the episode first was in it; -1 if never.
  // A jump during step t counts as entering at t + 1, so a mode reached on the last step shows.
  std::vector<int> first_step_in_mode;
  int final_mode = -1;  // the mode the episode ended in (-1 without modes)
  int end_cause = -1;   // why it ended: an index into EvalResult::end_causes (-1 if not said)
  // The env's trace (EvalResult::trace_names) at the end of the episode's first step: where the
  // scene started (e.g. where the box stood), for sorting outcomes by starting condition.
  std::vector<float> start_trace;
  // The trace at the episode's last step, before the env reset it: where the scene ended (e.g.
  // how far the ball rolled past the target), for telling why an episode did not succeed.
  std::vector<float> end_trace;
};

struct EvalResult {
  std::vector<EpisodeRecord> episodes;  // in env order
  std::vector<std::string> metric_names;
  std::vector<MetricKind> metric_kinds;  // one per metric_names entry, from the env's spec
  std::vector<double> metric_means;
  double mean_return = 0, mean_length = 0;
  std::vector<std::string> modes;
  Eigen::MatrixXd transition_counts;     // M x M, row = from, col = to
  std::vector<std::string> end_causes;   // the env's names for why an episode ends (may be empty)
  std::vector<std::string> trace_names;  // rows of start_trace and end_trace (may be empty)
  bool rho_terminations = false;         // the rho bounds ended episodes too (as in training)
  bool sampled_actions = false;          // actions drawn around the means, as in training
  Eigen::MatrixXd transition_probabilities() const;
  double metric(const std::string& name) const;  // mean of a named metric; throws if unknown
  int success_metric() const;                    // index of the kSuccess metric, -1 if none
  int trace_row(const std::string& name) const;  // its row in the traces, -1 if none
  // Per episode, the named rows of one of its traces (&EpisodeRecord::start_trace or end_trace),
  // in the order of `names`; empty when a name is not in the trace or an episode lacks it.
  std::vector<std::vector<double>> trace_values(const std::vector<std::string>& names,
                                                std::vector<float> EpisodeRecord::*trace) const;

  // Per mode, over the episodes that entered it: how many did, the mean first step in it and the
  // mean number of steps from then to the episode's end (e.g. how long a robot stood after a kick).
  struct ModeEntry {
    int episodes = 0;
    double first_step = 0, steps_after = 0;
    int ended_in = 0;  // episodes that ended in this mode
  };
  std::vector<ModeEntry> mode_entries() const;
  // Per end_causes entry, the episodes that ended for that reason.
  std::vector<int> end_cause_counts() const;
  // Per end_causes entry (row) and final mode (column), the episodes that ended for that reason
  // in that mode: where in the task each cause strikes (e.g. falls in reach vs. in detach).
  // 0 x 0 without end causes or without modes.
  Eigen::MatrixXi end_causes_by_mode() const;
  // Per end_causes entry, the median length of the episodes it ended (0 where none): whether a
  // cause strikes early (a first-second fall) or late.
  std::vector<double> end_cause_median_lengths() const;
};

// Called after every step with the batch and which envs are still in their first episode.
using StepObserver = std::function<void(const StepBatch&, const Mask& counted)>;

// The env is reset with `seed` and switched to evaluation mode; all of its envs are evaluated.
// Whether the rho bounds end episodes there is the env's setting (eval.rho_terminations).
EvalResult evaluate(VecEnv& env, Controller& controller, uint64_t seed,
                    const StepObserver& observer = {});
EvalResult evaluate(VecEnv& env, Policy& policy, uint64_t seed, const StepObserver& observer = {});

}  // namespace ogmp::rl
