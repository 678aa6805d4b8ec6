#pragma once
// The oracle's reference for every env: H+1 samples (k = 0..H over the horizon t_H) of a
// D-dimensional reference state. Stored D x ((H+1)·N): env e's window is one contiguous block.
#include <Eigen/Core>

namespace ogmp::oracle {

class ReferenceWindow {
 public:
  ReferenceWindow() = default;
  ReferenceWindow(int dim, int horizon_steps, int num_envs)
      : dim_(dim),
        samples_(horizon_steps + 1),
        data_(Eigen::MatrixXf::Zero(dim, (horizon_steps + 1) * num_envs)) {}

  int dim() const { return dim_; }
  int samples() const { return samples_; }  // H + 1
  int num_envs() const { return samples_ == 0 ? 0 : static_cast<int>(data_.cols()) / samples_; }

  // Reference state of env `env` at sample k (D x 1).
  auto at(int env, int k) { return data_.col(env * samples_ + k); }
  auto at(int env, int k) const { return data_.col(env * samples_ + k); }
  // Env `env`'s whole window (D x (H+1)).
  auto window(int env) const { return data_.middleCols(env * samples_, samples_); }

  // Every window (D x ((H+1)·N)), for checkpoints.
  const Eigen::MatrixXf& data() const { return data_; }
  Eigen::MatrixXf& data() { return data_; }

  // Gathers each env's sample at its own phase into out (D x N).
  template <typename PhaseArray>
  void gather(const PhaseArray& phase, Eigen::MatrixXf& out) const {
    const int n = num_envs();
    out.resize(dim_, n);
    for (int e = 0; e < n; ++e) out.col(e) = at(e, phase[e]);
  }

 private:
  int dim_ = 0;
  int samples_ = 0;
  Eigen::MatrixXf data_;
};

}  // namespace ogmp::oracle
