#pragma once
// The parameters of a gated recurrent layer with G gates (LSTM 4, GRU 3), laid out as PyTorch
// lays them out: W_ih (G·H x in), W_hh (G·H x H), b_ih (G·H), b_hh (G·H), one after another in
// the network's ParameterSet. Views of a gradient buffer use the same offsets.
#include <Eigen/Core>
#include <cmath>

#include "common/rng.hpp"
#include "rl/gemm_blocking.hpp"
#include "rl/parameters.hpp"

namespace ogmp::rl {

class RecurrentWeights {
 public:
  using Matrix = Eigen::Map<Eigen::MatrixXf>;
  using ConstMatrix = Eigen::Map<const Eigen::MatrixXf>;
  using Vector = Eigen::Map<Eigen::VectorXf>;
  using ConstVector = Eigen::Map<const Eigen::VectorXf>;

  RecurrentWeights() = default;
  RecurrentWeights(ParameterSet& params, int gates, int in, int hidden)
      : rows_(static_cast<Eigen::Index>(gates) * hidden), in_(in), hidden_(hidden) {
    pin_gemm_blocking();
    w_ih_ = params.add(rows_ * in);
    w_hh_ = params.add(rows_ * hidden);
    b_ih_ = params.add(rows_);
    b_hh_ = params.add(rows_);
  }

  // PyTorch's default: every weight and bias ~ U(-1/sqrt(H), 1/sqrt(H)), in layout order.
  void init(float* params, Rng& rng) const {
    const double bound = 1.0 / std::sqrt(static_cast<double>(hidden_));
    for (Eigen::Index i = w_ih_; i < b_hh_ + rows_; ++i)
      params[i] = static_cast<float>(rng.uniform(-bound, bound));
  }

  ConstMatrix w_ih(const float* p) const { return {p + w_ih_, rows_, in_}; }
  ConstMatrix w_hh(const float* p) const { return {p + w_hh_, rows_, hidden_}; }
  ConstVector b_ih(const float* p) const { return {p + b_ih_, rows_}; }
  ConstVector b_hh(const float* p) const { return {p + b_hh_, rows_}; }
  Matrix w_ih(float* p) const { return {p + w_ih_, rows_, in_}; }
  Matrix w_hh(float* p) const { return {p + w_hh_, rows_, hidden_}; }
  Vector b_ih(float* p) const { return {p + b_ih_, rows_}; }
  Vector b_hh(float* p) const { return {p + b_hh_, rows_}; }

 private:
  Eigen::Index rows_ = 0, in_ = 0, hidden_ = 0;
  Eigen::Index w_ih_ = 0, w_hh_ = 0, b_ih_ = 0, b_hh_ = 0;
};

}  // namespace ogmp::rl
