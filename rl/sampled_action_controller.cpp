#include "rl/sampled_action_controller.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace ogmp::rl {

SampledActionController::SampledActionController(Controller& means, Eigen::VectorXf std,
                                                 uint64_t seed)
    : means_(means), std_(std::move(std)), seed_(seed) {
  for (Eigen::Index a = 0; a < std_.size(); ++a) {
    if (!std::isfinite(std_[a]) || std_[a] < 0.0f)
      throw Error("sampled actions: the policy's standard deviation of action " +
                  std::to_string(a) + " is " + std::to_string(std_[a]) +
                  " (not a finite value >= 0)");
  }
}

void SampledActionController::check_env(const EnvSpec& env, const std::string& task) const {
  means_.check_env(env, task);
  if (env.action_dim != std_.size()) {
    throw Error("sampled actions: the policy has " + std::to_string(std_.size()) +
                " action deviations for " + task + "'s " + std::to_string(env.action_dim) +
                " actions");
  }
}

void SampledActionController::act(const StepBatch& batch, Eigen::MatrixXf& actions) {
  means_.act(batch, actions);
  if (actions.rows() != std_.size()) {
    throw Error("sampled actions: " + std::to_string(actions.rows()) + " actions for " +
                std::to_string(std_.size()) + " deviations");
  }
  for (Eigen::Index e = static_cast<Eigen::Index>(noise_.size()); e < actions.cols(); ++e)
    noise_.push_back(Rng::stream(seed_, StreamFamily::kActionNoise, static_cast<uint64_t>(e)));
  for (Eigen::Index e = 0; e < actions.cols(); ++e) {
    Rng& rng = noise_[static_cast<size_t>(e)];
    for (Eigen::Index a = 0; a < actions.rows(); ++a) actions(a, e) += std_[a] * rng.normal();
  }
}

}  // namespace ogmp::rl
