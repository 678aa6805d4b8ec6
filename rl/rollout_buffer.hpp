#pragma once
// What one rollout collected, preallocated [T x N]: sample (t, e) is column / entry t*N + e.
// During collection env e's entries are written only by the thread that handles env e.
#include <Eigen/Core>

#include "common/memory_budget.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

struct RolloutBuffer {
  RolloutBuffer(int steps, int envs, int obs_dim, int action_dim)
      : steps(checked_steps(steps, envs, obs_dim, action_dim)),
        envs(envs),
        obs(obs_dim, static_cast<Eigen::Index>(steps) * envs),
        actions(action_dim, static_cast<Eigen::Index>(steps) * envs),
        mu(action_dim, static_cast<Eigen::Index>(steps) * envs),
        log_prob(static_cast<Eigen::Index>(steps) * envs),
        values(static_cast<Eigen::Index>(steps) * envs),
        rewards(static_cast<Eigen::Index>(steps) * envs),
        returns(static_cast<Eigen::Index>(steps) * envs),
        advantages(static_cast<Eigen::Index>(steps) * envs),
        dones(static_cast<Eigen::Index>(steps) * envs),
        log_std(action_dim),
        last_values(envs) {}

  // Recurrent policies: the memory state entering every step (S x TN), as rsl_rl stores it.
  void allocate_states(int actor_rows, int critic_rows) {
    actor_state.setZero(actor_rows, size());
    critic_state.setZero(critic_rows, size());
  }

  // Refuses, before anything is allocated, a rollout that cannot fit in memory; returns steps.
  static int checked_steps(int steps, int envs, int obs_dim, int action_dim) {
    const double samples = static_cast<double>(steps) * envs;
    const double floats =
        samples * (obs_dim + 2.0 * action_dim + 6) + samples / 4;  // 6 vectors; dones 1 byte
    check_memory_estimate(floats * sizeof(float),
                          "the rollout buffer (train.steps_per_env x env.num_envs)",
                          std::to_string(steps) + " steps x " + std::to_string(envs) + " envs x " +
                              std::to_string(obs_dim) + " observations");
    return steps;
  }

  Eigen::Index index(int t, int e) const { return static_cast<Eigen::Index>(t) * envs + e; }
  Eigen::Index size() const { return static_cast<Eigen::Index>(steps) * envs; }

  int steps, envs;
  Eigen::MatrixXf obs;           // normalised observations the actions were taken on (O x TN)
  Eigen::MatrixXf actions;       // sampled actions, unclipped (A x TN)
  Eigen::MatrixXf mu;            // action means at collection (A x TN)
  Eigen::VectorXf log_prob;      // log pi_old(a|s) (TN)
  Eigen::VectorXf values;        // V_old(s) (TN)
  Eigen::VectorXf rewards;       // rewards incl. time-out bootstrap (TN)
  Eigen::VectorXf returns;       // GAE returns (TN)
  Eigen::VectorXf advantages;    // GAE advantages (TN), normalised before the update
  Mask dones;                    // terminated or truncated (TN)
  Eigen::VectorXf log_std;       // policy log-std at collection (A)
  Eigen::VectorXf last_values;   // V(s_T) for bootstrapping (N)
  Eigen::MatrixXf actor_state;   // actor memory state before each step; empty if feedforward
  Eigen::MatrixXf critic_state;  // critic memory state before each step; empty if feedforward
};

}  // namespace ogmp::rl
