#include "rl/gru.hpp"

#include <cmath>

#include "common/error.hpp"
#include "rl/gemm_blocking.hpp"
#include "rl/sequence_state.hpp"

namespace ogmp::rl {
namespace {

using ConstMap = Eigen::Map<const Eigen::MatrixXf>;
using Map = Eigen::Map<Eigen::MatrixXf>;
using VecMap = Eigen::Map<Eigen::VectorXf>;
using ConstVecMap = Eigen::Map<const Eigen::VectorXf>;

}  // namespace

Gru::Gru(ParameterSet& params, int in, int hidden) : in_(in), hidden_(hidden) {
  pin_gemm_blocking();
  const Eigen::Index g = 3 * static_cast<Eigen::Index>(hidden);
  w_ih_ = params.add(g * in);
  w_hh_ = params.add(g * hidden);
  b_ih_ = params.add(g);
  b_hh_ = params.add(g);
}

void Gru::init(float* params, Rng& rng) const {
  const double bound = 1.0 / std::sqrt(static_cast<double>(hidden_));
  const Eigen::Index g = 3 * static_cast<Eigen::Index>(hidden_);
  for (Eigen::Index i = w_ih_; i < b_hh_ + g; ++i) params[i] = static_cast<float>(rng.uniform(-bound, bound));
}

const Eigen::MatrixXf& Gru::forward(const float* params, const MatRef& x, int batch, const MatRef& state,
                                    const uint8_t* reset, Workspace& ws) const {
  const int h = hidden_;
  const Eigen::Index tb = x.cols();
  if (batch < 1 || tb % batch != 0 || x.rows() != in_) throw Error("gru: input is not (in x T*batch)");
  if (state.cols() != 0 && (state.cols() != batch || state.rows() != h)) throw Error("gru: state is not (H x batch)");
  ws.steps = static_cast<int>(tb / batch);
  ws.batch = batch;
  if (reset != nullptr) ws.reset.assign(reset, reset + tb);
  else ws.reset.clear();
  const uint8_t* r = reset != nullptr ? ws.reset.data() : nullptr;

  const ConstMap w_ih(params + w_ih_, 3 * h, in_);
  const ConstMap w_hh(params + w_hh_, 3 * h, h);
  const ConstVecMap b_ih(params + b_ih_, 3 * h), b_hh(params + b_hh_, 3 * h);
  ws.x = x;
  ws.gates.resize(3 * h, tb);
  ws.hn.resize(h, tb);
  ws.h_prev.resize(h, tb);
  ws.out.resize(h, tb);
  ws.gh.resize(3 * h, batch);
  // The input projection of every step at once: one GEMM over all T*B columns.
  ws.gates.colwise() = b_ih;  // the GEMM accumulates onto the bias: no zero-fill pass
  ws.gates.noalias() += w_ih * ws.x;

  for (int t = 0; t < ws.steps; ++t) {
    const Eigen::Index col = static_cast<Eigen::Index>(t) * batch;
    const Eigen::Index last = t > 0 ? col - batch : 0;  // step t - 1 (not read at t = 0)
    auto hp = ws.h_prev.middleCols(col, batch);
    detail::enter_step(hp, t, state, ws.out.middleCols(last, batch), r);
    ws.gh.noalias() = w_hh * hp;
    ws.gh.colwise() += b_hh;
    auto g = ws.gates.middleCols(col, batch);
    g.topRows(2 * h) = (g.topRows(2 * h) + ws.gh.topRows(2 * h)).array().logistic();  // r, z
    ws.hn.middleCols(col, batch) = ws.gh.bottomRows(h);
    g.bottomRows(h) = (g.bottomRows(h).array() + g.topRows(h).array() * ws.gh.bottomRows(h).array()).tanh();
    const auto z = g.middleRows(h, h).array();
    ws.out.middleCols(col, batch) = (1.0f - z) * g.bottomRows(h).array() + z * hp.array();
  }
  return ws.out;
}

void Gru::final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const {
  state = ws.out.middleCols(static_cast<Eigen::Index>(ws.steps - 1) * ws.batch, ws.batch);
}

void Gru::backward(const float* params, Workspace& ws, const MatRef& dout, float* grad, Eigen::MatrixXf* dx,
                   Eigen::MatrixXf* dstate) const {
  const int h = hidden_;
  const int batch = ws.batch;
  const Eigen::Index tb = static_cast<Eigen::Index>(ws.steps) * batch;
  const uint8_t* rs = ws.reset.empty() ? nullptr : ws.reset.data();
  const ConstMap w_ih(params + w_ih_, 3 * h, in_);
  const ConstMap w_hh(params + w_hh_, 3 * h, h);
  ws.dgx.resize(3 * h, tb);
  ws.dgh.resize(3 * h, tb);
  ws.dh.setZero(h, batch);  // gradient arriving at h_t from step t + 1
  for (int t = ws.steps - 1; t >= 0; --t) {
    const Eigen::Index col = static_cast<Eigen::Index>(t) * batch;
    const auto g = ws.gates.middleCols(col, batch).array();
    const auto r = g.topRows(h), z = g.middleRows(h, h), n = g.bottomRows(h);
    const auto hp = ws.h_prev.middleCols(col, batch).array();
    const auto hn = ws.hn.middleCols(col, batch).array();
    ws.dh += dout.middleCols(col, batch);
    auto dx_t = ws.dgx.middleCols(col, batch).array();
    auto dh_t = ws.dgh.middleCols(col, batch).array();
    // h' = (1 - z) n + z h: d/dn = 1 - z, d/dz = h - n, d/dh (direct) = z.
    dx_t.bottomRows(h) = ws.dh.array() * (1.0f - z) * (1.0f - n.square());  // through tanh(n)
    dx_t.middleRows(h, h) = ws.dh.array() * (hp - n) * z * (1.0f - z);       // through sigmoid(z)
    dx_t.topRows(h) = dx_t.bottomRows(h) * hn * r * (1.0f - r);               // through r * hn
    dh_t.topRows(2 * h) = dx_t.topRows(2 * h);
    dh_t.bottomRows(h) = dx_t.bottomRows(h) * r;
    ws.carry = ws.dh.array() * z;
    ws.dh.noalias() = w_hh.transpose() * ws.dgh.middleCols(col, batch);
    ws.dh += ws.carry;
    detail::cut_at_resets(ws.dh, t, rs);  // a reset replaced h_{t-1} with zero
  }
  if (dstate != nullptr) *dstate = ws.dh;
  Map gw_ih(grad + w_ih_, 3 * h, in_);
  Map gw_hh(grad + w_hh_, 3 * h, h);
  gw_ih.noalias() += ws.dgx * ws.x.transpose();
  gw_hh.noalias() += ws.dgh * ws.h_prev.transpose();
  ws.db = ws.dgx.rowwise().sum();
  VecMap(grad + b_ih_, 3 * h) += ws.db;
  ws.db = ws.dgh.rowwise().sum();
  VecMap(grad + b_hh_, 3 * h) += ws.db;
  if (dx != nullptr) {
    dx->resize(in_, tb);
    dx->noalias() = w_ih.transpose() * ws.dgx;
  }
}

}  // namespace ogmp::rl
