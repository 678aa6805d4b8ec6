// A VecEnv whose steps a test writes by hand, for checks whose expected numbers are worked out
// on paper (episode bookkeeping, memory resets, bootstraps). The base fills the spec and a zeroed
// batch with reward 1 per env and step; a test overrides step() (and reset() where its first
// observation matters) and edits batch_ from the step count t_.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rl/vec_env.hpp"

namespace ogmp::test {

class ScriptedEnv : public rl::VecEnv {
 public:
  ScriptedEnv(int num_envs, int max_episode_steps, std::vector<std::string> episode_metrics = {},
              std::vector<std::string> mode_names = {}) {
    spec_.num_envs = num_envs;
    spec_.obs_dim = 1;
    spec_.action_dim = 1;
    spec_.max_episode_steps = max_episode_steps;
    spec_.reward_terms = {"constant"};
    spec_.episode_metrics = std::move(episode_metrics);
    spec_.mode_names = std::move(mode_names);
    batch_.obs = Eigen::MatrixXf::Zero(1, num_envs);
    batch_.reward = Eigen::VectorXf::Ones(num_envs);
    batch_.reward_terms = Eigen::MatrixXf::Ones(1, num_envs);
    batch_.terminated = batch_.truncated = rl::Mask::Zero(num_envs);
    batch_.mode_from = batch_.mode_to = batch_.mode = Eigen::ArrayXi::Zero(num_envs);
    batch_.episode_metrics =
        Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(spec_.episode_metrics.size()), num_envs);
  }

  const rl::EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t) override { t_ = 0; }
  const rl::StepBatch& batch() const override { return batch_; }
  void set_evaluation(bool) override {}
  // The step count is the whole state, so a resumed run continues the script where it stopped.
  std::string save_state() const override { return std::to_string(t_); }
  std::string load_state(std::string_view s) override {
    t_ = std::stoi(std::string(s));
    return {};
  }

 protected:
  rl::EnvSpec spec_;
  rl::StepBatch batch_;
  int t_ = 0;
};

}  // namespace ogmp::test
