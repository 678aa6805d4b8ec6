#pragma once
// Progress lines of a long evaluation (stderr): at each quarter of the episode's step limit, how
// many of its episodes are still running. The lines depend on the episodes only, not on the wall
// clock, so two evaluations of the same episodes print the same text (the interop tests compare
// whole outputs); evaluations of fewer than kMinEnvSteps env steps print none.
#include <cstdio>

#include "rl/vec_env.hpp"

namespace ogmp::app {

class EvalProgress {
 public:
  static constexpr long long kMinEnvSteps = 50000;  // ~100 episodes of a 15 s task

  EvalProgress(int episodes, int max_episode_steps, std::FILE* out = stderr);
  // After each evaluated step; `running` marks the episodes not yet finished.
  void observe(const rl::Mask& running);

 private:
  int episodes_, max_steps_;
  std::FILE* out_;
  bool on_;
  int step_ = 0, quarter_ = 1;
};

}  // namespace ogmp::app
