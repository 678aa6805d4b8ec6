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
  const double n = static_cast<double>(b.advantages.size());
  double sum = 0.0;
  for (Eigen::Index i = 0; i < b.advantages.size(); ++i) sum += b.advantages[i];
  const double mean = sum / n;
  double sq = 0.0;
  for (Eigen::Index i = 0; i < b.advantages.size(); ++i)
    sq += (b.advantages[i] - mean) * (b.advantages[i] - mean);
  // torch.std is unbiased (n - 1).
  const double std = std::sqrt(sq / std::max(1.0, n - 1.0));
  b.advantages = ((b.advantages.array().cast<double>() - mean) / (std + 1e-8)).cast<float>();
}

}  // namespace ogmp::rl
