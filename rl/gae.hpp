#pragma once
// Generalised advantage estimation (Schulman et al. 2016), rsl_rl's form:
//   delta_t = r_t + (1 - done_t) gamma V_{t+1} - V_t
//   A_t     = delta_t + (1 - done_t) gamma lambda A_{t+1},   returns_t = A_t + V_t
// Time-outs are bootstrapped when rewards are collected (r_t += gamma V_t on truncation),
// and done_t includes them, so the sum is cut there.
#include "common/communicator.hpp"
#include "rl/env_blocks.hpp"
#include "rl/rollout_buffer.hpp"

namespace ogmp::rl {

void compute_advantages(RolloutBuffer& buffer, float gamma, float lambda);
// (A - mean) / (std + 1e-8) over the whole rollout.
void normalize_advantages(RolloutBuffer& buffer);
// The same over the rollouts of every rank: sums within each block of envs (step by step), then
// over the blocks in order (rl/env_blocks.hpp). One block holding every env is the above.
void normalize_advantages(RolloutBuffer& buffer, const EnvBlocks& blocks, Communicator& comm);

}  // namespace ogmp::rl
