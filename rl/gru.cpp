#include "rl/gru.hpp"

#include <cmath>

#include "common/error.hpp"
#include "rl/sequence_state.hpp"

namespace ogmp::rl {
Gru::Gru(ParameterSet& params, int in, int hidden)
    : in_(in), hidden_(hidden), weights_(params, 3, in, hidden) {}

void Gru::init(float* params, Rng& rng) const {
  weights_.init(params, rng);
}

const Eigen::MatrixXf& Gru::forward(const float* params, const MatRef& x, int batch,
                                    const MatRef& state, const uint8_t* reset,
                                    Workspace& ws) const {
  const int h = hidden_;
  const Eigen::Index tb = x.cols();
  if (batch < 1 || tb % batch != 0 || x.rows() != in_)
    throw Error("gru: input is not (in x T*batch)");
  if (state.cols() != 0 && (state.cols() != batch || state.rows() != h))
    throw Error("gru: state is not (H x batch)");
  ws.steps = static_cast<int>(tb / batch);
  ws.batch = batch;
  if (reset != nullptr)
    ws.reset.assign(reset, reset + tb);
  else
    ws.reset.clear();
  const uint8_t* r = reset != nullptr ? ws.reset.data() : nullptr;

  const auto w_ih = weights_.w_ih(params);
  const auto w_hh = weights_.w_hh(params);
  const auto b_ih = weights_.b_ih(params), b_hh = weights_.b_hh(params);
  ws.x = x;
  ws.gates.resize(3 * h, tb);
  ws.hn.resize(h, tb);
  ws.h_prev.resize(h, tb);
  ws.out.resize(h, tb);
  ws.gh.resize(3 * h, batch);
  // The input projection of every step at once: one GEMM over all T*B columns.
  ws.gates.colwise() = b_ih;  // the GEMM accumulates onto the bias: no zero-fill pass
  add_product(products_, w_ih, ws.x, ws.gates);

  for (int t = 0; t < ws.steps; ++t) {
    const Eigen::Index col = static_cast<Eigen::Index>(t) * batch;
    const Eigen::Index last = t > 0 ? col - batch : 0;  // step t - 1 (not read at t = 0)
    auto hp = ws.h_prev.middleCols(col, batch);
    detail::enter_step(hp, t, state, ws.out.middleCols(last, batch), r);
    set_product(products_, w_hh, hp, ws.gh);
    ws.gh.colwise() += b_hh;
    auto g = ws.gates.middleCols(col, batch);
    g.topRows(2 * h) = (g.topRows(2 * h) + ws.gh.topRows(2 * h)).array().logistic();  // r, z
    ws.hn.middleCols(col, batch) = ws.gh.bottomRows(h);
    g.bottomRows(h) =
        (g.bottomRows(h).array() + g.topRows(h).array() * ws.gh.bottomRows(h).array()).tanh();
    const auto z = g.middleRows(h, h).array();
    ws.out.middleCols(col, batch) = (1.0f - z) * g.bottomRows(h).array() + z * hp.array();
  }
  return ws.out;
}

void Gru::final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const {
  state = ws.out.middleCols(static_cast<Eigen::Index>(ws.steps - 1) * ws.batch, ws.batch);
}

void Gru::backward(const float* params, Workspace& ws, const MatRef& dout, float* grad,
                   Eigen::MatrixXf* dx, Eigen::MatrixXf* dstate) const {
  const int h = hidden_;
  const int batch = ws.batch;
  const Eigen::Index tb = static_cast<Eigen::Index>(ws.steps) * batch;
  const uint8_t* rs = ws.reset.empty() ? nullptr : ws.reset.data();
  const auto w_ih = weights_.w_ih(params);
  const auto w_hh = weights_.w_hh(params);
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
    dx_t.middleRows(h, h) = ws.dh.array() * (hp - n) * z * (1.0f - z);      // through sigmoid(z)
    dx_t.topRows(h) = dx_t.bottomRows(h) * hn * r * (1.0f - r);             // through r * hn
    dh_t.topRows(2 * h) = dx_t.topRows(2 * h);
    dh_t.bottomRows(h) = dx_t.bottomRows(h) * r;
    ws.carry = ws.dh.array() * z;
    set_product_atb(products_, w_hh, ws.dgh.middleCols(col, batch), ws.dh);
    ws.dh += ws.carry;
    detail::cut_at_resets(ws.dh, t, rs);  // a reset replaced h_{t-1} with zero
  }
  if (dstate != nullptr) *dstate = ws.dh;
  auto gw_ih = weights_.w_ih(grad);
  auto gw_hh = weights_.w_hh(grad);
  add_product_abt(products_, ws.dgx, ws.x, gw_ih);
  add_product_abt(products_, ws.dgh, ws.h_prev, gw_hh);
  ws.db = ws.dgx.rowwise().sum();
  weights_.b_ih(grad) += ws.db;
  ws.db = ws.dgh.rowwise().sum();
  weights_.b_hh(grad) += ws.db;
  if (dx != nullptr) {
    dx->resize(in_, tb);
    set_product_atb(products_, w_ih, ws.dgx, *dx);
  }
}

}  // namespace ogmp::rl
