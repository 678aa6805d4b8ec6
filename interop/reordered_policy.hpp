#pragma once
// A policy trained with another joint order, run in ours: its observation rows are gathered
// from the env's (policy row i = env row obs_rows[i]) and its actions scattered back (env
// action k = policy action action_rows[k]). How Isaac Lab policies (breadth-first joints) run
// on our robots (depth-first joints).
#include <memory>
#include <vector>

#include "rl/inference_policy.hpp"

namespace ogmp::interop {

class ReorderedPolicy : public rl::InferencePolicy {
 public:
  ReorderedPolicy(std::unique_ptr<rl::InferencePolicy> inner, std::vector<int> obs_rows,
                  std::vector<int> action_rows)
      : inner_(std::move(inner)),
        obs_rows_(std::move(obs_rows)),
        action_rows_(std::move(action_rows)) {}

  void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    obs_.resize(static_cast<Eigen::Index>(obs_rows_.size()), obs.cols());
    for (size_t i = 0; i < obs_rows_.size(); ++i)
      obs_.row(static_cast<Eigen::Index>(i)) = obs.row(obs_rows_[i]);
    inner_->act(obs_, policy_actions_);
    actions.resize(static_cast<Eigen::Index>(action_rows_.size()), obs.cols());
    for (size_t k = 0; k < action_rows_.size(); ++k)
      actions.row(static_cast<Eigen::Index>(k)) = policy_actions_.row(action_rows_[k]);
  }
  void reset(const rl::Mask& dones) override { inner_->reset(dones); }
  void reset_all() override { inner_->reset_all(); }

 private:
  std::unique_ptr<rl::InferencePolicy> inner_;
  std::vector<int> obs_rows_, action_rows_;
  Eigen::MatrixXf obs_, policy_actions_;
};

}  // namespace ogmp::interop
