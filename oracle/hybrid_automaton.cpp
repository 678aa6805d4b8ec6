#include "oracle/hybrid_automaton.hpp"

#include <algorithm>

namespace ogmp::oracle {

HybridAutomaton::HybridAutomaton(ModeGraph graph, int horizon_steps, int num_envs)
    : graph_(std::move(graph)), horizon_(horizon_steps) {
  if (horizon_steps < 1) throw Error("oracle horizon must be at least one step");
  for (int m = 0; m < graph_.size(); ++m) rank_of_.push_back(graph_.rank(m));
  mode_ = ModeArray::Zero(num_envs);
  previous_mode_ = ModeArray::Zero(num_envs);
  phase_ = Eigen::ArrayXi::Zero(num_envs);
  max_rank_ = Eigen::ArrayXi::Constant(num_envs, rank_of_[0]);
  switched_ = Mask::Zero(num_envs);
  replan_ = Mask::Zero(num_envs);
}

void HybridAutomaton::begin(const Mask& envs, const ModeArray& initial_mode) {
  for (int e = 0; e < num_envs(); ++e) {
    if (!envs[e]) continue;
    mode_[e] = initial_mode[e];
    previous_mode_[e] = initial_mode[e];
    max_rank_[e] = rank_of_[static_cast<size_t>(initial_mode[e])];
    phase_[e] = 0;
    switched_[e] = 0;
    replan_[e] = 1;
  }
}

void HybridAutomaton::advance_phase() {
  phase_ = (phase_ + 1).min(horizon_);
}

void HybridAutomaton::transition(const ModeArray& region_mode) {
  previous_mode_ = mode_;
  for (int e = 0; e < num_envs(); ++e) {
    const int from = mode_[e];
    const int to = region_mode[e];
    const bool jump = to != from && graph_.permits(from, to);
    if (jump) {
      mode_[e] = to;
      max_rank_[e] = std::max(max_rank_[e], rank_of_[static_cast<size_t>(to)]);
    }
    switched_[e] = jump ? 1 : 0;
    replan_[e] = (jump || phase_[e] >= horizon_) ? 1 : 0;
  }
}

void HybridAutomaton::finish_replan() {
  for (int e = 0; e < num_envs(); ++e) {
    if (replan_[e]) phase_[e] = 0;
  }
}

void HybridAutomaton::preference(Eigen::ArrayXf& out) const {
  out.resize(num_envs());
  for (int e = 0; e < num_envs(); ++e) {
    out[e] = rank_of_[static_cast<size_t>(mode_[e])] < max_rank_[e] ? -1.0f : 0.0f;
  }
}

}  // namespace ogmp::oracle
