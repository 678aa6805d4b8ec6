#pragma once
// Inference-only policy: observation normaliser + actor, loaded from a checkpoint. It needs no
// oracle and no critic, as in the paper's deployment; `ogmp eval` and `ogmp play` use it.
#include <filesystem>

#include "rl/actor_critic.hpp"
#include "rl/checkpoint.hpp"
#include "rl/normalizer.hpp"

namespace ogmp::rl {

// The sections a policy needs, shared by the training checkpoint writer and the Policy loader.
void write_policy_sections(Checkpoint& ck, const ActorCritic& model, const Normalizer& normalizer);
void read_policy_sections(const Checkpoint& ck, ActorCritic& model, Normalizer& normalizer);
ActorCriticSpec read_policy_spec(const Checkpoint& ck);

class Policy {
 public:
  explicit Policy(const std::filesystem::path& checkpoint);
  Policy(const ActorCriticSpec& spec, const Eigen::VectorXf& params, const Normalizer& normalizer);

  // Deterministic actions (the Gaussian means) for raw observations (O x N) -> (A x N).
  void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions);

  const ActorCriticSpec& spec() const { return model_.spec(); }
  const std::string& config_toml() const { return config_toml_; }

 private:
  ActorCritic model_;
  Normalizer normalizer_;
  std::string config_toml_;
  Eigen::MatrixXf obs_norm_;
  std::vector<ActorCritic::Workspace> workspaces_;
};

// Where a run directory keeps its newest checkpoint.
std::filesystem::path latest_checkpoint(const std::filesystem::path& run_dir);

}  // namespace ogmp::rl
