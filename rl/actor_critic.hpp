#pragma once
// Separate actor and critic networks plus a state-independent log-std, all in one ParameterSet.
// Each network is an MLP, optionally behind its own recurrent memory (LSTM or GRU) as in
// rsl_rl's ActorCriticRecurrent: obs -> memory -> MLP. The actor and critic memories are
// separate, so each has its own state.
#include <string>
#include <vector>

#include "rl/memory.hpp"
#include "rl/mlp.hpp"

namespace ogmp::rl {

// The network's shape. Value-initialised on purpose: the defaults live in the task TOML's
// [policy] section (app::policy_spec_from), and a test or benchmark sets what it uses.
struct ActorCriticSpec {
  int obs_dim = 0;
  int action_dim = 0;
  std::vector<int> actor_hidden;
  std::vector<int> critic_hidden;
  float init_noise_std = 0.0f;
  MemoryKind memory = MemoryKind::kNone;  // kNone: plain MLPs
  int memory_hidden = 0;                  // units of the recurrent layer (memory != kNone)
  // How the products are computed ([learner]); not part of the policy's function, so policy
  // files do not store it and a loaded policy runs Eigen f32.
  LearnerProducts products;
};

// How a batch of observations is laid out for a recurrent network: T blocks of `batch`
// columns (step t of sequence b in column t*batch + b); `state` points to the (S x batch)
// states entering step 0 (nullptr = zero), reset[t*batch + b] != 0 zeroes sequence b's state
// before step t. batch = 0 means one step over all columns. Feedforward networks ignore it.
struct Recurrence {
  int batch = 0;
  const float* state = nullptr;
  const uint8_t* reset = nullptr;
};

class ActorCritic {
 public:
  struct Workspace {
    Mlp::Workspace actor, critic;
    Memory::Workspace actor_memory, critic_memory;
    Eigen::MatrixXf dmemory;  // d loss / d memory output (H x TB)
  };

  ActorCritic(const ActorCriticSpec& spec, uint64_t seed);

  // Action means (A x TB) for a batch of normalised observations (O x TB).
  const Eigen::MatrixXf& actor_forward(const float* params, const MatRef& obs, Workspace& ws,
                                       const Recurrence& rec = {}) const;
  // Values (1 x TB).
  const Eigen::MatrixXf& critic_forward(const float* params, const MatRef& obs, Workspace& ws,
                                        const Recurrence& rec = {}) const;
  // Backpropagate through the last forward into the parameter gradient (BPTT through the memory;
  // the states it started from are data, as in rsl_rl).
  void actor_backward(const float* params, Workspace& ws, const MatRef& dmu, float* grad) const;
  void critic_backward(const float* params, Workspace& ws, const MatRef& dv, float* grad) const;
  // The memory states after the last forward's final step (S x batch).
  void actor_final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const {
    actor_memory_.final_state(ws.actor_memory, state);
  }
  void critic_final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const {
    critic_memory_.final_state(ws.critic_memory, state);
  }

  bool recurrent() const { return actor_memory_.active(); }
  // Rows of one env's memory state (0 when feedforward).
  int actor_state_rows() const { return actor_memory_.state_rows(); }
  int critic_state_rows() const { return critic_memory_.state_rows(); }

  Eigen::VectorXf log_std(const float* params) const {
    return Eigen::Map<const Eigen::VectorXf>(params + log_std_offset_, spec_.action_dim);
  }
  Eigen::Index log_std_offset() const { return log_std_offset_; }
  // Parameters [0, critic_offset) belong to the actor (incl. log-std), the rest to the critic.
  Eigen::Index critic_offset() const { return critic_offset_; }

  // The spec as run: its products resolved for this build and CPU (resolve_learner_products).
  const ActorCriticSpec& spec() const { return spec_; }
  ParameterSet& params() { return params_; }
  const ParameterSet& params() const { return params_; }
  const Mlp& actor() const { return actor_; }
  const Mlp& critic() const { return critic_; }

 private:
  ActorCriticSpec spec_;
  ParameterSet params_;
  Memory actor_memory_, critic_memory_;
  Mlp actor_, critic_;
  Eigen::Index log_std_offset_ = 0;
  Eigen::Index critic_offset_ = 0;
};

}  // namespace ogmp::rl
