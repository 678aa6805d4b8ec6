#pragma once
// Evaluation with training's exploration noise: every action drawn from the policy's Gaussian,
// mean + std * z, as the runner draws it while training (rl/runner.cpp). With the rho bounds
// kept on (eval.rho_terminations) the evaluated episodes are then run as training runs them,
// which is what says why training episodes end (`ogmp eval --sample-actions`).
//
// One noise stream per env (Rng::stream(seed, kActionNoise, env)), drawn in env order on the
// calling thread: an env's noise depends on the seed and its index only, not on the number of
// envs or threads.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "common/rng.hpp"
#include "rl/controller.hpp"

namespace ogmp::rl {

class SampledActionController final : public Controller {
 public:
  // `std`: one standard deviation per action (a policy's exp(log_std)); all finite and >= 0.
  SampledActionController(Controller& means, Eigen::VectorXf std, uint64_t seed);

  void act(const StepBatch& batch, Eigen::MatrixXf& actions) override;
  void reset(const Mask& dones) override { means_.reset(dones); }
  void reset_all() override { means_.reset_all(); }
  void check_env(const EnvSpec& env, const std::string& task) const override;

 private:
  Controller& means_;
  Eigen::VectorXf std_;
  uint64_t seed_;
  std::vector<Rng> noise_;  // per env, made on the first act()
};

}  // namespace ogmp::rl
