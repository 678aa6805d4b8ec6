// The learner settings the tests were written against. rl::PpoConfig and rl::RunnerConfig carry
// no defaults (the project's live in the task TOMLs), so each test starts from these and changes
// what it checks: rsl_rl's usual PPO values with 5 epochs x 4 minibatches, and the runner's
// reach-avoid [train] values.
#pragma once

#include "rl/ppo.hpp"
#include "rl/runner.hpp"

namespace ogmp::test {

inline rl::PpoConfig test_ppo_config() {
  rl::PpoConfig p;
  p.clip_param = 0.2f;
  p.gamma = 0.99f;
  p.lam = 0.95f;
  p.value_loss_coef = 1.0f;
  p.entropy_coef = 0.0f;
  p.learning_rate = 1e-3f;
  p.adaptive_lr = true;
  p.desired_kl = 0.01f;
  p.min_lr = 1e-5f;
  p.max_lr = 1e-2f;
  p.max_grad_norm = 1.0f;
  p.use_clipped_value_loss = true;
  p.num_learning_epochs = 5;
  p.num_mini_batches = 4;
  p.chunk_size = 512;
  return p;
}

inline rl::RunnerConfig test_runner_config() {
  rl::RunnerConfig r;
  r.steps_per_env = 24;
  r.seed = 1;
  r.empirical_normalization = true;
  r.inference_chunk = 256;
  r.episode_window = 200;
  return r;
}

}  // namespace ogmp::test
