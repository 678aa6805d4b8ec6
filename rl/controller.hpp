#pragma once
// What an evaluation runs: anything that turns a batch's observations (and, for a controller
// that needs them, the oracle's current modes) into actions. A trained Policy is one; the
// multi-policy baseline (one policy per oracle mode, rl/mode_switched_policy.hpp) is another.
#include <Eigen/Core>

#include "rl/policy.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::rl {

class Controller {
 public:
  virtual ~Controller() = default;
  // Actions (A x N) for the batch's observations; batch.mode says each env's current mode.
  virtual void act(const StepBatch& batch, Eigen::MatrixXf& actions) = 0;
  // The envs whose episode ended: their next action starts a new episode.
  virtual void reset(const Mask& dones) = 0;
  // Every env starts afresh.
  virtual void reset_all() = 0;
  // Throws, naming `task`, when the controller cannot act in an env of this spec.
  virtual void check_env(const EnvSpec& /*env*/, const std::string& /*task*/) const {}
};

// A single policy, whatever the mode (a checkpoint's, or one read from another format).
class PolicyController final : public Controller {
 public:
  explicit PolicyController(InferencePolicy& policy) : policy_(policy) {}
  void act(const StepBatch& batch, Eigen::MatrixXf& actions) override {
    policy_.act(batch.obs, actions);
  }
  void reset(const Mask& dones) override { policy_.reset(dones); }
  void reset_all() override { policy_.reset_all(); }
  void check_env(const EnvSpec& env, const std::string& task) const override {
    policy_.check_env(env, task);
  }

 private:
  InferencePolicy& policy_;
};

}  // namespace ogmp::rl
