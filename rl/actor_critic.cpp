#include "rl/actor_critic.hpp"

#include <cmath>

#include "common/error.hpp"

namespace ogmp::rl {

ActorCritic::ActorCritic(const ActorCriticSpec& spec, uint64_t seed) : spec_(spec) {
  if (spec.obs_dim < 1 || spec.action_dim < 1) throw Error("actor-critic needs obs_dim and action_dim >= 1");
  if (!(spec.init_noise_std > 0.0f)) throw Error("policy.init_noise_std must be positive");
  // Layout: [actor | log-std | critic], so each network's gradient is one contiguous block.
  actor_ = Mlp(params_, spec.obs_dim, spec.actor_hidden, spec.action_dim);
  log_std_offset_ = params_.add(spec.action_dim);
  critic_offset_ = params_.size();
  critic_ = Mlp(params_, spec.obs_dim, spec.critic_hidden, 1);
  Rng rng = Rng::stream(seed, StreamFamily::kNetworkInit, 0);
  actor_.init(params_.data(), rng);
  critic_.init(params_.data(), rng);
  params_.values().segment(log_std_offset_, spec.action_dim).setConstant(std::log(spec.init_noise_std));
}

}  // namespace ogmp::rl
