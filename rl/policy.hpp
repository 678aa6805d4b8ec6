#pragma once
// Inference-only policy: observation normaliser + actor, loaded from a checkpoint. It needs no
// oracle and no critic, as in the paper's deployment; `ogmp eval` and `ogmp play` use it.
// A recurrent policy keeps each env's actor memory state between calls to act(); call
// reset(dones) after every env step so that a new episode starts from a zero state.
#include <filesystem>

#include "rl/actor_critic.hpp"
#include "rl/checkpoint.hpp"
#include "rl/inference_policy.hpp"
#include "rl/normalizer.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

// The sections a policy needs, shared by the training checkpoint writer and the Policy loader.
void write_policy_sections(Checkpoint& ck, const ActorCritic& model, const Normalizer& normalizer);
void read_policy_sections(const Checkpoint& ck, ActorCritic& model, Normalizer& normalizer);
ActorCriticSpec read_policy_spec(const Checkpoint& ck);
// "checkpoint 'PATH' (task 'soccer-kick', robot 'berkeley_humanoid')", from its config section.
std::string describe_checkpoint(const Checkpoint& ck);

class Policy : public InferencePolicy {
 public:
  explicit Policy(const std::filesystem::path& checkpoint);
  explicit Policy(const Checkpoint& ck);  // one already read (ogmp inspect also reads its state)
  Policy(const ActorCriticSpec& spec, const Eigen::VectorXf& params, const Normalizer& normalizer);

  // Deterministic actions (the Gaussian means) for raw observations (O x N) -> (A x N).
  // Recurrent: advances each env's memory state (all zero on the first call, or when N changes).
  void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override;
  // Zeroes the memory state of the envs whose episode ended (no-op for feedforward policies).
  void reset(const Mask& dones) override;
  // Zeroes every env's memory state.
  void reset_all() override { state_.resize(0, 0); }
  const Eigen::MatrixXf& memory_state() const { return state_; }  // (S x N), empty if feedforward

  const ActorCriticSpec& spec() const { return model_.spec(); }
  // The Gaussian's standard deviations, exp(log_std): what training's actions spread around the
  // means act() returns (rl/sampled_action_controller.hpp draws them for an evaluation).
  Eigen::VectorXf action_std() const;
  Eigen::VectorXf log_std() const;  // their logarithms, as the network holds them
  // Throws ogmp::Error, naming the checkpoint's task and robot and `task` (e.g. "task
  // 'reach-avoid'"), unless the policy's observation and action sizes are the env's.
  void check_env(const EnvSpec& env, const std::string& task) const override;
  const std::string& config_toml() const { return config_toml_; }

 private:
  ActorCritic model_;
  Normalizer normalizer_;
  std::string config_toml_;
  std::string source_ = "the policy";  // describe_checkpoint() of the file it came from
  Eigen::MatrixXf obs_norm_;
  Eigen::MatrixXf state_;  // actor memory state per env (S x N)
  std::vector<ActorCritic::Workspace> workspaces_;
};

// A run directory's newest intact checkpoint: latest.ckpt, or (with a warning on stderr) the
// newest iter_N.ckpt that reads when latest.ckpt is missing or damaged (rl/checkpoint_files.hpp).
std::filesystem::path latest_checkpoint(const std::filesystem::path& run_dir);

}  // namespace ogmp::rl
