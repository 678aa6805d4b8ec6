#pragma once
// The learner's only view of a task: a batch of N environments stepped together.
//
// Layout: one column per env (obs is O x N), so env e's slot is one contiguous column that
// the thread which stepped env e writes; no gathers, no locks. Done envs reset themselves at
// the end of step() ("same-step" auto-reset): obs then holds the new episode's first
// observation and episode_metrics the finished episode's figures.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.hpp"

namespace ogmp::rl {

using Mask = Eigen::Array<uint8_t, Eigen::Dynamic, 1>;

// What an episode metric counts, so that logs and reports format it without knowing the task.
enum class MetricKind {
  kSuccess,  // 0 or 1 per episode: the task's success, its headline figure (at most one per task)
  kRate,     // 0 or 1 per episode: shown as a percentage of episodes
  kCount,    // events per episode: shown as a mean
};

// One named slice of the observation vector.
struct ObservationRange {
  std::string name;
  int offset = 0;
  int size = 0;
};

struct EnvSpec {
  int num_envs = 0;
  int obs_dim = 0;
  int action_dim = 0;
  int max_episode_steps = 0;
  float control_dt = 0.0f;                       // seconds per env step
  std::vector<std::string> reward_terms;         // rows of StepBatch::reward_terms
  std::vector<std::string> episode_metrics;      // rows of StepBatch::episode_metrics
  std::vector<MetricKind> episode_metric_kinds;  // one per episode_metrics entry
  std::vector<ObservationRange>
      observation_segments;              // the rows of StepBatch::obs, in order (may be empty)
  std::vector<std::string> mode_names;   // oracle modes (empty if none)
  std::vector<std::string> trace_names;  // rows of StepBatch::trace (for plots)
  std::vector<std::string> obs_names;  // rows of StepBatch::obs (for deployment; empty if unnamed)
  // Why an episode can end, one name per StepBatch::end_cause value (empty: the env does not say).
  std::vector<std::string> end_causes;

  // Index of the kSuccess metric, -1 if the task has none.
  int success_metric() const {
    for (size_t k = 0; k < episode_metric_kinds.size(); ++k) {
      if (episode_metric_kinds[k] == MetricKind::kSuccess) return static_cast<int>(k);
    }
    return -1;
  }
  // The kind of episode metric k; a metric without a declared kind is a rate.
  MetricKind metric_kind(size_t k) const {
    return k < episode_metric_kinds.size() ? episode_metric_kinds[k] : MetricKind::kRate;
  }
};

struct StepBatch {
  Eigen::MatrixXf obs;              // observation after the step (O x N)
  Eigen::VectorXf reward;           // total reward of the step (N), = column sums of reward_terms
  Eigen::MatrixXf reward_terms;     // each named term, already weighted (K x N)
  Mask terminated;                  // episode ended by failure or bound (N)
  Mask truncated;                   // episode ended by the time limit (N)
  Eigen::ArrayXi mode_from;         // oracle mode during the step (N)
  Eigen::ArrayXi mode_to;           // oracle mode after the step's transition (N)
  Eigen::ArrayXi mode;              // mode the next step starts in, after any reset (N)
  Eigen::MatrixXf episode_metrics;  // finished episode's metrics where done (E x N)
  // Where done, why the episode ended: an index into spec().end_causes (N; empty if it has none).
  Eigen::ArrayXi end_cause;
  Eigen::MatrixXf trace;  // named state for plots, before any reset (spec().trace_names x N)
};

// Where an env's step time goes, cumulative since construction (seconds).
struct EnvTiming {
  double physics = 0;  // the simulator (or the model's integrator)
  double task = 0;     // oracle, rewards, terminations, observations, resets
};

class VecEnv {
 public:
  virtual ~VecEnv() = default;
  virtual const EnvSpec& spec() const = 0;
  // Starts every env afresh with the random streams of `seed`; fills batch().obs.
  virtual void reset(uint64_t seed) = 0;
  // Advances every env by one control step with actions (A x N).
  virtual void step(const Eigen::MatrixXf& actions) = 0;
  virtual const StepBatch& batch() const = 0;
  // Evaluation mode: reference (rho) terminations off, no random initial episode length.
  virtual void set_evaluation(bool on) = 0;
  // Everything needed to continue bit-exactly after a resume (random streams, episode state,
  // the simulator's state). load_state returns "" when the envs continue exactly; else it has
  // started new episodes and returns why (a checkpoint of an older build), for a warning.
  virtual std::string save_state() const = 0;
  virtual std::string load_state(std::string_view bytes) = 0;
  virtual EnvTiming timing() const { return {}; }

  // Data-parallel runs (common/communicator.hpp), where each rank holds a block of the envs:
  // the state of the whole run from the ranks' save_state() (rank order; parts[k] holds
  // envs[k] envs), and the share of envs [first, first + count) of a whole run's state. Both
  // are byte for byte what one process holding every env saves. The defaults suit a state that
  // does not depend on the envs a process holds.
  virtual std::string merge_states(const std::vector<std::string>& parts,
                                   const std::vector<int>& envs) const {
    (void)envs;
    for (const std::string& p : parts) {
      if (p != parts.front()) throw Error("the ranks' env states differ where they must agree");
    }
    return parts.front();
  }
  virtual std::string slice_state(std::string_view whole, int total, int first, int count) const {
    (void)total, (void)first, (void)count;
    return std::string(whole);
  }
};

}  // namespace ogmp::rl
