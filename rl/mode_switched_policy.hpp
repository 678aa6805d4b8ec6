#pragma once
// The multi-policy baseline of the paper (§V, "Single-policy vs. Multi-policy"): one policy per
// oracle mode, each trained on its own mode only; at run time the oracle acts as the finite
// state machine that picks, per env and step, the policy of the env's current mode.
//
// Every policy sees every env's observations each step, so each keeps a memory state per env;
// when an env enters a mode, that mode's policy starts it from a zero memory, as its training
// episodes started in that mode. An episode's end zeroes every policy's memory of the env.
#include <memory>
#include <vector>

#include "rl/controller.hpp"

namespace ogmp::rl {

class ModeSwitchedPolicy final : public Controller {
 public:
  // policies[k] acts in mode k; all must have the same observation and action sizes.
  explicit ModeSwitchedPolicy(std::vector<std::unique_ptr<Policy>> policies);

  void act(const StepBatch& batch, Eigen::MatrixXf& actions) override;
  void reset(const Mask& dones) override;
  void reset_all() override;
  void check_env(const EnvSpec& env, const std::string& task) const override {
    for (const auto& p : policies_) p->check_env(env, task);
  }

  int num_modes() const { return static_cast<int>(policies_.size()); }
  // How many env steps each mode's policy has acted in, since construction.
  const std::vector<long long>& steps_per_mode() const { return steps_per_mode_; }

 private:
  std::vector<std::unique_ptr<Policy>> policies_;
  std::vector<Eigen::MatrixXf> proposals_;  // per mode: its policy's actions for every env
  Eigen::ArrayXi previous_mode_;  // per env: the mode of its last action, -1 at an episode's start
  std::vector<long long> steps_per_mode_;
  Mask entered_;
};

}  // namespace ogmp::rl
