#pragma once
// Separate actor and critic MLPs plus a state-independent log-std, all in one ParameterSet.
#include <string>
#include <vector>

#include "rl/mlp.hpp"

namespace ogmp::rl {

struct ActorCriticSpec {
  int obs_dim = 0;
  int action_dim = 0;
  std::vector<int> actor_hidden{256, 128};
  std::vector<int> critic_hidden{256, 128};
  float init_noise_std = 1.0f;
};

class ActorCritic {
 public:
  struct Workspace {
    Mlp::Workspace actor, critic;
  };

  ActorCritic(const ActorCriticSpec& spec, uint64_t seed);

  // Action means (A x B) for a batch of normalised observations (O x B).
  const Eigen::MatrixXf& actor_forward(const float* params, const MatRef& obs, Workspace& ws) const {
    return actor_.forward(params, obs, ws.actor);
  }
  // Values (1 x B).
  const Eigen::MatrixXf& critic_forward(const float* params, const MatRef& obs, Workspace& ws) const {
    return critic_.forward(params, obs, ws.critic);
  }
  void actor_backward(const float* params, Workspace& ws, const MatRef& dmu, float* grad) const {
    actor_.backward(params, ws.actor, dmu, grad, nullptr);
  }
  void critic_backward(const float* params, Workspace& ws, const MatRef& dv, float* grad) const {
    critic_.backward(params, ws.critic, dv, grad, nullptr);
  }

  Eigen::VectorXf log_std(const float* params) const {
    return Eigen::Map<const Eigen::VectorXf>(params + log_std_offset_, spec_.action_dim);
  }
  Eigen::Index log_std_offset() const { return log_std_offset_; }
  // Parameters [0, critic_offset) belong to the actor (incl. log-std), the rest to the critic.
  Eigen::Index critic_offset() const { return critic_offset_; }

  const ActorCriticSpec& spec() const { return spec_; }
  ParameterSet& params() { return params_; }
  const ParameterSet& params() const { return params_; }
  const Mlp& actor() const { return actor_; }
  const Mlp& critic() const { return critic_; }

 private:
  ActorCriticSpec spec_;
  ParameterSet params_;
  Mlp actor_, critic_;
  Eigen::Index log_std_offset_ = 0;
  Eigen::Index critic_offset_ = 0;
};

}  // namespace ogmp::rl
