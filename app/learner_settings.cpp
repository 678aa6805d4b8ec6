#include "app/learner_settings.hpp"

namespace ogmp::app {
namespace {

// Layer widths, as a checkpoint's policy spec allows them (rl/policy.cpp); the memory estimate
// refuses what would not fit before anything is allocated.
constexpr int64_t kMaxWidth = 1 << 20;

std::vector<int> to_int(const std::vector<int64_t>& v) {
  return {v.begin(), v.end()};
}

}  // namespace

rl::ActorCriticSpec policy_spec_from(const Config& c, int obs_dim, int action_dim) {
  rl::ActorCriticSpec s;
  s.obs_dim = obs_dim;
  s.action_dim = action_dim;
  s.actor_hidden = to_int(c.integers("policy.actor_hidden", 1, kMaxWidth));
  s.critic_hidden = to_int(c.integers("policy.critic_hidden", 1, kMaxWidth));
  s.init_noise_std = static_cast<float>(c.real("policy.init_noise_std", 1e-6, 100.0));
  s.memory = rl::memory_kind_from_name(c.choice("policy.memory", {"none", "lstm", "gru"}));
  s.memory_hidden = static_cast<int>(c.integer("policy.memory_hidden", 1, 4096));
  s.products.backend = rl::gemm_backend_from_name(c.choice("learner.gemm", {"eigen", "onednn"}));
  s.products.precision = rl::precision_from_name(c.choice("learner.precision", {"fp32", "bf16"}));
  return s;
}

rl::PpoConfig ppo_config_from(const Config& c) {
  rl::PpoConfig p;
  p.learning_rate = static_cast<float>(c.real("ppo.learning_rate", 1e-8, 1.0));
  p.adaptive_lr = c.choice("ppo.schedule", {"adaptive", "fixed"}) == "adaptive";
  p.desired_kl = static_cast<float>(c.real("ppo.desired_kl", 1e-8, 10.0));
  p.min_lr = static_cast<float>(c.real("ppo.min_learning_rate", 1e-12, 1.0));
  p.max_lr = static_cast<float>(c.real("ppo.max_learning_rate", 1e-12, 1.0));
  if (p.max_lr < p.min_lr) {
    throw Error("ppo.max_learning_rate (" + c.origin("ppo.max_learning_rate") +
                ") must be at least ppo.min_learning_rate");
  }
  p.clip_param = static_cast<float>(c.real("ppo.clip_param", 1e-6, 1.0));
  p.gamma = static_cast<float>(c.real("ppo.gamma", 0.0, 1.0));
  p.lam = static_cast<float>(c.real("ppo.lam", 0.0, 1.0));
  p.value_loss_coef = static_cast<float>(c.real("ppo.value_loss_coef", 0.0, 1e6));
  p.use_clipped_value_loss = c.boolean("ppo.use_clipped_value_loss");
  p.entropy_coef = static_cast<float>(c.real("ppo.entropy_coef", 0.0, 1e3));
  p.max_grad_norm = static_cast<float>(c.real("ppo.max_grad_norm", 1e-8, 1e6));
  p.num_learning_epochs = static_cast<int>(c.integer("ppo.num_learning_epochs", 1, 1000));
  p.num_mini_batches = static_cast<int>(c.integer("ppo.num_mini_batches", 1, 1 << 20));
  p.chunk_size = static_cast<int>(c.integer("ppo.chunk_size", 1, 1 << 24));
  return p;
}

rl::RunnerConfig runner_config_from(const Config& c) {
  rl::RunnerConfig r;
  r.steps_per_env = static_cast<int>(c.integer("train.steps_per_env", 1, 100000));
  r.seed = static_cast<uint64_t>(c.integer("train.seed", 0));  // any int64 >= 0
  r.empirical_normalization = c.boolean("train.empirical_normalization");
  r.inference_chunk = static_cast<int>(c.integer("train.inference_chunk", 1, 1 << 20));
  r.episode_window = static_cast<int>(c.integer("train.episode_window", 1, 1 << 20));
  return r;
}

TrainSettings train_settings_from(const Config& c) {
  TrainSettings t;
  t.iterations = static_cast<int>(c.integer("train.iterations", 1, 100000000));
  t.threads = static_cast<int>(c.integer("train.threads", 0, 4096));
  t.checkpoint_every = static_cast<int>(c.integer("train.checkpoint_every", 1, 100000000));
  t.rank_timeout_s = c.real("train.rank_timeout_s", 1.0, 1e6);
  return t;
}

}  // namespace ogmp::app
