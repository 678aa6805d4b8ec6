// A policy that commands action 0 everywhere (joint targets at the default pose on the
// loco-manipulation tasks): for tests that need episodes to run, not to succeed.
#pragma once

#include "rl/policy.hpp"

namespace ogmp::test {

class ZeroPolicy final : public rl::InferencePolicy {
 public:
  explicit ZeroPolicy(int action_dim) : action_dim_(action_dim) {}
  void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions.setZero(action_dim_, obs.cols());
  }
  void reset(const rl::Mask&) override {}
  void reset_all() override {}

 private:
  int action_dim_;
};

}  // namespace ogmp::test
