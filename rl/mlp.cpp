#include "rl/mlp.hpp"

#include <algorithm>
#include <numeric>

#include "rl/bf16_rounding.hpp"
#include "rl/packet_lanes.hpp"

namespace ogmp::rl {
namespace {

using lanes::In;
using lanes::kLanes;
using lanes::Lane;
using lanes::Out;

// The one-pass loops below work through a layer in runs of this many floats, each rounded to
// bf16 (where the products want it) while it is still in L1.
constexpr Eigen::Index kRun = 64 * kLanes;

void round_run(const float* src, Eigen::Index n, uint16_t* out) {
  round_to_bf16(GemmOperand{src, n, 1, n}, out);
}

// a = ELU(a + b), column by column (b: a.rows()), and its bf16 copy into a16 where set: one pass
// where the separate passes (bias, then ELU) computed every element the same way. The vectorised
// ELU, max(x, 0) + exp(min(x, 0)) - 1, is Eigen's packet exp on whole packets only (its scalar
// path calls std::exp), so a layer whose size is no whole number of packets keeps both passes.
void bias_elu(Eigen::MatrixXf& a, const Eigen::Map<const Eigen::VectorXf>& b, bool vectorized,
              uint16_t* a16, Eigen::VectorXf& bias_run) {
  const Eigen::Index rows = a.rows(), n = a.size();
  float* p = a.data();
  if (!vectorized) {  // std::exp on every element: no packets to keep apart
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      float* col = p + j * rows;
      for (Eigen::Index i = 0; i < rows; ++i) col[i] = elu(col[i] + b[i]);
    }
    if (a16 != nullptr) round_run(p, n, a16);
    return;
  }
  if (!lanes::whole_packets(p, n)) {
    a.colwise() += b;
    a = a.array().max(0.0f) + (a.array().min(0.0f).exp() - 1.0f);
    if (a16 != nullptr) round_run(p, n, a16);
    return;
  }
  // The bias repeated over whole packets: a packet of a (any column boundary inside it) reads
  // its biases from the same offset of this run, which repeats every lcm(rows, lanes) floats.
  const Eigen::Index period = std::lcm(rows, static_cast<Eigen::Index>(kLanes));
  bias_run.resize(period);
  for (Eigen::Index k = 0; k < period; ++k) bias_run[k] = b[k % rows];
  Eigen::Index t = 0;
  for (Eigen::Index k0 = 0; k0 < n; k0 += kRun) {
    const Eigen::Index end = std::min(n, k0 + kRun);
    for (Eigen::Index k = k0; k < end; k += kLanes) {
      const Lane v = In(p + k) + In(bias_run.data() + t);
      Out(p + k) = v.max(0.0f) + (v.min(0.0f).exp() - 1.0f);
      t += kLanes;
      if (t == period) t = 0;
    }
    if (a16 != nullptr) round_run(p + k0, end - k0, a16 + k0);
  }
}

// delta = dy * ELU'(y) for the ELU's output y (the derivative is 1 where y > 0, else y + 1), and
// its bf16 copy into d16 where set.
void elu_backward(const Eigen::MatrixXf& dy, const Eigen::MatrixXf& y, bool vectorized,
                  Eigen::MatrixXf& delta, uint16_t* d16) {
  delta.resize(dy.rows(), dy.cols());
  const Eigen::Index n = delta.size();
  float* d = delta.data();
  const float* g = dy.data();
  const float* v = y.data();
  if (!vectorized) {
    for (Eigen::Index k = 0; k < n; ++k) d[k] = g[k] * (v[k] > 0.0f ? 1.0f : v[k] + 1.0f);
    if (d16 != nullptr) round_run(d, n, d16);
    return;
  }
  if (!lanes::whole_packets(d, n)) {
    delta = dy.array() * (y.array().min(0.0f) + 1.0f);  // the same values, SIMD
    if (d16 != nullptr) round_run(d, n, d16);
    return;
  }
  for (Eigen::Index k0 = 0; k0 < n; k0 += kRun) {
    const Eigen::Index end = std::min(n, k0 + kRun);
    for (Eigen::Index k = k0; k < end; k += kLanes)
      Out(d + k) = In(g + k) * (In(v + k).min(0.0f) + 1.0f);
    if (d16 != nullptr) round_run(d + k0, end - k0, d16 + k0);
  }
}

}  // namespace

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
  const uint16_t* x16 = ws.act16[0].round(products(), ws.act[0]);
  for (size_t l = 0; l + 1 < n; ++l) {
    // The product, then bias, ELU and the next layer's bf16 input in one pass.
    Eigen::MatrixXf& a = ws.act[l + 1];
    layers_[l].product(params, ws.act[l], a, x16);
    uint16_t* a16 = ws.act16[l + 1].reserve(products(), a.rows(), a.cols());
    bias_elu(a, layers_[l].bias(params), vectorized_elu_, a16, ws.bias_run);
    x16 = a16;
  }
  layers_[n - 1].forward(params, ws.act[n - 1], ws.act[n], x16);
  return ws.act[n];
}

void Mlp::backward(const float* params, Workspace& ws, const MatRef& dout, float* grad,
                   Eigen::MatrixXf* dx) const {
  const size_t n = layers_.size();
  ws.delta = dout;  // gradient w.r.t. the pre-activation of the current layer
  const uint16_t* dy16 = ws.delta16.round(products(), ws.delta);
  for (size_t l = n; l-- > 0;) {
    const bool need_dx = l > 0 || dx != nullptr;
    layers_[l].backward(params, ws.act[l], ws.delta, grad, need_dx ? &ws.delta_next : nullptr,
                        ws.act16[l].data(), dy16);
    if (l == 0) break;
    // Through the ELU of layer l-1, with the bf16 copy the next products read, in one pass.
    uint16_t* d16 = ws.delta16.reserve(products(), ws.delta_next.rows(), ws.delta_next.cols());
    elu_backward(ws.delta_next, ws.act[l], vectorized_elu_, ws.delta, d16);
    dy16 = d16;
  }
  if (dx != nullptr) dx->swap(ws.delta_next);  // the input gradient, without a copy
}

}  // namespace ogmp::rl
