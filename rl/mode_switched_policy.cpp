#include "rl/mode_switched_policy.hpp"

#include <string>

#include "common/error.hpp"

namespace ogmp::rl {

ModeSwitchedPolicy::ModeSwitchedPolicy(std::vector<std::unique_ptr<Policy>> policies)
    : policies_(std::move(policies)),
      proposals_(policies_.size()),
      steps_per_mode_(policies_.size(), 0) {
  if (policies_.empty()) throw Error("multi-policy controller: no policies given");
  for (size_t k = 0; k < policies_.size(); ++k) {
    if (!policies_[k])
      throw Error("multi-policy controller: no policy for mode " + std::to_string(k));
    const ActorCriticSpec& a = policies_[0]->spec();
    const ActorCriticSpec& b = policies_[k]->spec();
    if (a.obs_dim != b.obs_dim || a.action_dim != b.action_dim) {
      throw Error("multi-policy controller: the policy of mode " + std::to_string(k) + " takes " +
                  std::to_string(b.obs_dim) + " observations and gives " +
                  std::to_string(b.action_dim) + " actions, the policy of mode 0 " +
                  std::to_string(a.obs_dim) + " and " + std::to_string(a.action_dim));
    }
  }
}

void ModeSwitchedPolicy::act(const StepBatch& batch, Eigen::MatrixXf& actions) {
  const Eigen::Index n = batch.obs.cols();
  if (batch.mode.size() != n) {
    throw Error("multi-policy controller: the env reports no current mode for each env (" +
                std::to_string(batch.mode.size()) + " for " + std::to_string(n) + " envs)");
  }
  if (previous_mode_.size() != n) previous_mode_ = Eigen::ArrayXi::Constant(n, -1);
  const int modes = num_modes();
  for (Eigen::Index e = 0; e < n; ++e) {
    if (batch.mode[e] < 0 || batch.mode[e] >= modes) {
      throw Error("multi-policy controller: env " + std::to_string(e) + " is in mode " +
                  std::to_string(batch.mode[e]) + ", which has no policy (" +
                  std::to_string(modes) + " given)");
    }
  }
  // A mode's policy takes an env over from a zero memory, as its own training episodes began.
  entered_.resize(n);
  for (int k = 0; k < modes; ++k) {
    for (Eigen::Index e = 0; e < n; ++e) entered_[e] = batch.mode[e] == k && previous_mode_[e] != k;
    if (entered_.any()) policies_[static_cast<size_t>(k)]->reset(entered_);
    policies_[static_cast<size_t>(k)]->act(batch.obs, proposals_[static_cast<size_t>(k)]);
  }
  actions.resize(proposals_[0].rows(), n);
  for (Eigen::Index e = 0; e < n; ++e) {
    const int k = batch.mode[e];
    actions.col(e) = proposals_[static_cast<size_t>(k)].col(e);
    previous_mode_[e] = k;
    steps_per_mode_[static_cast<size_t>(k)] += 1;
  }
}

void ModeSwitchedPolicy::reset(const Mask& dones) {
  for (auto& p : policies_) p->reset(dones);
  for (Eigen::Index e = 0; e < dones.size() && e < previous_mode_.size(); ++e) {
    if (dones[e]) previous_mode_[e] = -1;
  }
}

void ModeSwitchedPolicy::reset_all() {
  for (auto& p : policies_) p->reset_all();
  previous_mode_.resize(0);
}

}  // namespace ogmp::rl
