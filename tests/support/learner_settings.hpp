// The PPO settings the learner tests were written against. rl::PpoConfig carries no defaults
// (the project's live in the task TOMLs), so each test starts from these and changes what it
// checks; they are rsl_rl's usual values with 5 epochs x 4 minibatches.
#pragma once

#include "rl/ppo.hpp"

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
  p.max_grad_norm = 1.0f;
  p.use_clipped_value_loss = true;
  p.num_learning_epochs = 5;
  p.num_mini_batches = 4;
  p.chunk_size = 512;
  return p;
}

}  // namespace ogmp::test
