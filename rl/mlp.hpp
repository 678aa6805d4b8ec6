#pragma once
// Multi-layer perceptron: Linear -> ELU -> ... -> Linear (no activation on the output).
#include <vector>

#include "rl/linear.hpp"

namespace ogmp::rl {

// ELU(x) = x for x > 0, exp(x) - 1 otherwise; its derivative is 1 or exp(x) = ELU(x) + 1.
inline float elu(float x) {
  return x > 0.0f ? x : std::exp(x) - 1.0f;
}

class Mlp {
 public:
  // Activations kept from forward for backward; one per thread/chunk.
  struct Workspace {
    std::vector<Eigen::MatrixXf> act;  // act[0] = input, act[l+1] = layer l output
    Eigen::MatrixXf delta, delta_next;
    // bf16 products only: each layer's input and the current gradient, rounded once for the
    // forward product and the two backward products that read them.
    std::vector<Bf16Copy> act16;
    Bf16Copy delta16;
    Eigen::VectorXf bias_run;  // a layer's bias repeated over whole SIMD packets (rl/mlp.cpp)
  };

  Mlp() = default;
  // vectorized_elu: ELU through Eigen's SIMD exp instead of std::exp. It differs from std::exp
  // in the last bit, so the feedforward networks (whose committed results were produced with
  // std::exp) keep the scalar form; the recurrent networks, which have no such history, use it.
  Mlp(ParameterSet& params, int in, const std::vector<int>& hidden, int out,
      bool vectorized_elu = false);

  void init(float* params, Rng& rng) const;
  // Returns the output (out x B), stored in the workspace.
  const Eigen::MatrixXf& forward(const float* params, const MatRef& x, Workspace& ws) const;
  // Backpropagates d(loss)/d(output) (out x B) through the activations of the last forward;
  // accumulates parameter gradients into grad and writes d(loss)/d(input) into dx if given.
  void backward(const float* params, Workspace& ws, const MatRef& dout, float* grad,
                Eigen::MatrixXf* dx) const;

  void set_products(const LearnerProducts& p) {
    products_ = p;
    for (auto& l : layers_) l.set_products(p);
  }
  const LearnerProducts& products() const { return products_; }

  int in() const { return layers_.front().in(); }
  int out() const { return layers_.back().out(); }
  const std::vector<Linear>& layers() const { return layers_; }

 private:
  std::vector<Linear> layers_;
  bool vectorized_elu_ = false;
  LearnerProducts products_;
};

}  // namespace ogmp::rl
