#pragma once
// The pictures of an evaluation: the transition-matrix heatmap, trajectory panels and base
// heights, from the per-step traces of the evaluated episodes.
#include <filesystem>

#include "common/config.hpp"
#include "rl/evaluation.hpp"

namespace ogmp::app {

// Per-step traces of the evaluated episodes, collected by observe().
class EvalTraces {
 public:
  explicit EvalTraces(int max_episodes = 4096) : max_(max_episodes) {}
  void observe(const rl::StepBatch& b, const rl::Mask& counted);
  // traces()[episode][step] = trace column
  const std::vector<std::vector<Eigen::VectorXf>>& traces() const { return traces_; }

 private:
  int max_;
  std::vector<std::vector<Eigen::VectorXf>> traces_;
};

// Writes transition_matrix.svg and, where the task traces positions, trajectories.svg.
void write_eval_plots(const std::filesystem::path& dir, const Config& config,
                      const rl::EnvSpec& spec, const rl::EvalResult& result,
                      const EvalTraces& traces);

}  // namespace ogmp::app
