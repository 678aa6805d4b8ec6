#pragma once
// The mode/phase bookkeeping of a hybrid-automaton oracle, evaluated on a whole batch.
//
// Per env step, in this order:
//   1. advance_phase()      phase += 1 (the step just taken moves one sample along the window)
//   2. rewards, preference, rho bounds use the reference at the new phase
//   3. transition(region)   guard region -> permitted jump -> replan mask
//                           (replan = switched, or phase reached the horizon end H)
//   4. the concrete oracle regenerates the windows of replanned envs; their phase is 0
// Envs that start a new episode go through begin() instead of transition().
#include <vector>

#include "oracle/mode_graph.hpp"
#include "oracle/types.hpp"

namespace ogmp::oracle {

class HybridAutomaton {
 public:
  HybridAutomaton(ModeGraph graph, int horizon_steps, int num_envs);

  // New episodes for the selected envs, starting in `initial_mode` (no jump check), phase 0.
  void begin(const Mask& envs, const ModeArray& initial_mode);
  void advance_phase();
  // Applies the guard regions' wishes where the jump is permitted; sets switched() and replan().
  void transition(const ModeArray& region_mode);
  // Envs in replan() get phase 0 (call after regenerating their windows).
  void finish_replan();

  // r_preference / weight: -1 where the mode's rank is below the highest rank reached this
  // episode, else 0 (paper §IV-C). Equal ranks are never penalised.
  void preference(Eigen::ArrayXf& out) const;

  const ModeGraph& graph() const { return graph_; }
  int horizon_steps() const { return horizon_; }
  int num_envs() const { return static_cast<int>(mode_.size()); }
  const ModeArray& mode() const { return mode_; }
  const ModeArray& previous_mode() const { return previous_mode_; }  // mode before transition()
  const Eigen::ArrayXi& phase() const { return phase_; }
  const Eigen::ArrayXi& max_rank() const { return max_rank_; }
  const Mask& switched() const { return switched_; }
  const Mask& replan() const { return replan_; }

  // Raw access for checkpoints and tests.
  ModeArray& mutable_mode() { return mode_; }
  Eigen::ArrayXi& mutable_phase() { return phase_; }
  Eigen::ArrayXi& mutable_max_rank() { return max_rank_; }

 private:
  ModeGraph graph_;
  int horizon_;
  std::vector<int> rank_of_;  // rank per mode, for the batch loops
  ModeArray mode_, previous_mode_;
  Eigen::ArrayXi phase_, max_rank_;
  Mask switched_, replan_;
};

}  // namespace ogmp::oracle
