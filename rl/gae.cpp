#include "rl/gae.hpp"

#include <cmath>

namespace ogmp::rl {

void compute_advantages(RolloutBuffer& b, float gamma, float lambda) {
  for (int e = 0; e < b.envs; ++e) {
    float next_value = b.last_values[e];
    float next_advantage = 0.0f;
    for (int t = b.steps - 1; t >= 0; --t) {
      const Eigen::Index i = b.index(t, e);
      const float not_done = b.dones[i] ? 0.0f : 1.0f;
      const float delta = b.rewards[i] + not_done * gamma * next_value - b.values[i];
      const float advantage = delta + not_done * gamma * lambda * next_advantage;
      b.advantages[i] = advantage;
      b.returns[i] = advantage + b.values[i];
      next_value = b.values[i];
      next_advantage = advantage;
    }
  }
}

void normalize_advantages(RolloutBuffer& b) {
  SingleProcess one;
  normalize_advantages(b, EnvBlocks::whole(b.envs, b.envs), one);
}

void normalize_advantages(RolloutBuffer& b, const EnvBlocks& blocks, Communicator& comm) {
  const double n = static_cast<double>(blocks.total_envs) * b.steps;
  const auto block_sums = [&](auto&& term) {
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(1, blocks.local_blocks());
    for (int blk = 0; blk < blocks.local_blocks(); ++blk) {
      double s = 0.0;
      for (int t = 0; t < b.steps; ++t) {
        const int begin = blocks.block_begin(blk);
        for (int e = begin; e < begin + blocks.block_size(blk); ++e)
          s += term(b.advantages[b.index(t, e)]);
      }
      sums(0, blk) = s;
    }
    Eigen::VectorXd total;
    comm.ordered_sum(sums, total);
    return total[0];
  };
  const double mean = block_sums([](double a) { return a; }) / n;
  const double sq = block_sums([mean](double a) { return (a - mean) * (a - mean); });
  // torch.std is unbiased (n - 1).
  const double std = std::sqrt(sq / std::max(1.0, n - 1.0));
  b.advantages = ((b.advantages.array().cast<double>() - mean) / (std + 1e-8)).cast<float>();
}

}  // namespace ogmp::rl
