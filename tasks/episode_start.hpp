#pragma once
// What every task does when a run (re)starts all its episodes, in one place: seed the per-env
// reset streams, spread the first time-outs, and present a batch in which nothing happened yet.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/rng.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::tasks {

// One reset stream per env, seeded from (seed, global env index): the same draws whatever the
// thread count, and whatever the rank (env e of a rank whose first env is first_env is env
// first_env + e of the whole run).
inline void seed_reset_streams(uint64_t seed, std::vector<Rng>& rng, int first_env = 0) {
  for (size_t e = 0; e < rng.size(); ++e)
    rng[e] = Rng::stream(seed, StreamFamily::kEnvReset, static_cast<uint64_t>(first_env) + e);
}

// Starts each env at a random step of its first episode (as the reference implementation does:
// docs/reference-settings.md, "Environment"), so that time-outs, and
// with them the episode boundaries inside rollouts, are not synchronised across envs.
inline void spread_first_timeouts(std::vector<Rng>& rng, Eigen::ArrayXi& episode_step,
                                  int max_episode_steps) {
  for (Eigen::Index e = 0; e < episode_step.size(); ++e) {
    episode_step[e] = static_cast<int>(
        rng[static_cast<size_t>(e)].below(static_cast<uint32_t>(max_episode_steps)));
  }
}

// The batch a reset leaves: no reward, no episode end, every env in its current mode.
inline void clear_step_outcome(rl::StepBatch& batch, const Eigen::ArrayXi& mode) {
  batch.reward.setZero();
  batch.reward_terms.setZero();
  batch.terminated.setZero();
  batch.truncated.setZero();
  batch.mode_from = mode;
  batch.mode_to = mode;
  batch.mode = mode;
}

}  // namespace ogmp::tasks
