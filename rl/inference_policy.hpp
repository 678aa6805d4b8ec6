#pragma once
// What evaluation needs from a policy: deterministic actions for a batch of envs, and the
// memory of ended episodes cleared. rl::Policy (a checkpoint) implements it, and so can a
// policy read from another format (interop/ reads ONNX exports).
#include <Eigen/Core>
#include <string>

#include "rl/vec_env.hpp"

namespace ogmp::rl {

// Envs per network call: a batch is split into chunks of this many columns, each evaluated
// on its own (and in parallel). An equal split gives equal GEMM shapes, hence equal bits, in
// every implementation that follows it.
constexpr int kPolicyChunk = 256;

class InferencePolicy {
 public:
  virtual ~InferencePolicy() = default;
  // Deterministic actions for raw observations (O x N) -> (A x N); advances recurrent memory.
  virtual void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) = 0;
  // Zeroes the memory of the envs whose episode ended (no-op without memory).
  virtual void reset(const Mask& dones) = 0;
  // Zeroes every env's memory.
  virtual void reset_all() = 0;
  // Throws, naming `task`, when the policy cannot act in an env of this spec (observation and
  // action sizes); a policy that checks its sizes when it acts may leave this empty.
  virtual void check_env(const EnvSpec& /*env*/, const std::string& /*task*/) const {}
};

}  // namespace ogmp::rl
