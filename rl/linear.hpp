#pragma once
// Fully connected layer y = W x + b on a batch stored one sample per column.
#include <Eigen/Core>

#include "common/rng.hpp"
#include "rl/learner_products.hpp"
#include "rl/parameters.hpp"

namespace ogmp::rl {

using MatRef = Eigen::Ref<const Eigen::MatrixXf>;

class Linear {
 public:
  Linear() = default;
  Linear(ParameterSet& params, int in, int out);

  // PyTorch's default: W, b ~ U(-1/sqrt(in), 1/sqrt(in)).
  void init(float* params, Rng& rng) const;
  // y (out x B) = W x + b. x16: x's bf16 copy where the caller has one (Bf16Copy), which bf16
  // products read instead of rounding x again.
  void forward(const float* params, const MatRef& x, Eigen::MatrixXf& y,
               const uint16_t* x16 = nullptr) const;
  // y (out x B) = W x, the product alone, for a caller that adds b in its own pass (the MLP
  // adds it in its activation's pass); forward is this, then y.colwise() += b.
  void product(const float* params, const MatRef& x, Eigen::MatrixXf& y,
               const uint16_t* x16 = nullptr) const;
  Eigen::Map<const Eigen::VectorXf> bias(const float* params) const {
    return Eigen::Map<const Eigen::VectorXf>(params + b_, out_);
  }
  // Accumulates dW += dy x^T and db += sum(dy) into grad; writes dx = W^T dy if dx != nullptr.
  // x16, dy16: bf16 copies of x and dy, as for forward.
  void backward(const float* params, const MatRef& x, const MatRef& dy, float* grad,
                Eigen::MatrixXf* dx, const uint16_t* x16 = nullptr,
                const uint16_t* dy16 = nullptr) const;

  // Eigen (the default) or oneDNN at fp32 / bf16 (rl/learner_products.hpp).
  void set_products(const LearnerProducts& p) { products_ = p; }

  int in() const { return in_; }
  int out() const { return out_; }
  Eigen::Index weight_offset() const { return w_; }
  Eigen::Index bias_offset() const { return b_; }

 private:
  int in_ = 0, out_ = 0;
  Eigen::Index w_ = 0, b_ = 0;
  LearnerProducts products_;
};

}  // namespace ogmp::rl
