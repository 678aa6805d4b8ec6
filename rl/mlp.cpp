#include "rl/mlp.hpp"

namespace ogmp::rl {

Mlp::Mlp(ParameterSet& params, int in, const std::vector<int>& hidden, int out, bool vectorized_elu)
    : vectorized_elu_(vectorized_elu) {
  int prev = in;
  for (int h : hidden) {
    layers_.emplace_back(params, prev, h);
    prev = h;
  }
  layers_.emplace_back(params, prev, out);
}

void Mlp::init(float* params, Rng& rng) const {
  for (const auto& l : layers_) l.init(params, rng);
}

const Eigen::MatrixXf& Mlp::forward(const float* params, const MatRef& x, Workspace& ws) const {
  const size_t n = layers_.size();
  ws.act.resize(n + 1);
  ws.act16.resize(n);
  ws.act[0] = x;
  for (size_t l = 0; l < n; ++l) {
    const uint16_t* x16 = ws.act16[l].round(products(), ws.act[l]);
    layers_[l].forward(params, ws.act[l], ws.act[l + 1], x16);
    if (l + 1 == n) break;
    Eigen::MatrixXf& a = ws.act[l + 1];
    // ELU(x) = max(x, 0) + exp(min(x, 0)) - 1, one SIMD pass (Eigen 3.4's select is scalar).
    if (vectorized_elu_)
      a = a.array().max(0.0f) + (a.array().min(0.0f).exp() - 1.0f);
    else
      a = a.unaryExpr([](float v) { return elu(v); });
  }
  return ws.act[n];
}

void Mlp::backward(const float* params, Workspace& ws, const MatRef& dout, float* grad,
                   Eigen::MatrixXf* dx) const {
  const size_t n = layers_.size();
  ws.delta = dout;  // gradient w.r.t. the pre-activation of the current layer
  for (size_t l = n; l-- > 0;) {
    const bool need_dx = l > 0 || dx != nullptr;
    const uint16_t* dy16 = ws.delta16.round(products(), ws.delta);
    layers_[l].backward(params, ws.act[l], ws.delta, grad, need_dx ? &ws.delta_next : nullptr,
                        ws.act16[l].data(), dy16);
    if (l == 0) break;
    // Through the ELU of layer l-1: derivative is 1 where the output > 0, else output + 1.
    if (vectorized_elu_)
      ws.delta = ws.delta_next.array() * (ws.act[l].array().min(0.0f) + 1.0f);  // same values, SIMD
    else
      ws.delta = ws.delta_next.array() *
                 ws.act[l].array().unaryExpr([](float y) { return y > 0.0f ? 1.0f : y + 1.0f; });
  }
  if (dx != nullptr) *dx = ws.delta_next;
}

}  // namespace ogmp::rl
