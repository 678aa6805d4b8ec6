#include "rl/lstm.hpp"

#include <cmath>

#include "common/error.hpp"
#include "rl/lstm_cell.hpp"
#include "rl/sequence_state.hpp"

namespace ogmp::rl {
Lstm::Lstm(ParameterSet& params, int in, int hidden)
    : in_(in), hidden_(hidden), weights_(params, 4, in, hidden) {}

void Lstm::init(float* params, Rng& rng) const {
  weights_.init(params, rng);
}

const Eigen::MatrixXf& Lstm::forward(const float* params, const MatRef& x, int batch,
                                     const MatRef& state, const uint8_t* reset,
                                     Workspace& ws) const {
  const int h = hidden_;
  const Eigen::Index tb = x.cols();
  if (batch < 1 || tb % batch != 0 || x.rows() != in_)
    throw Error("lstm: input is not (in x T*batch)");
  if (state.cols() != 0 && (state.cols() != batch || state.rows() != 2 * h))
    throw Error("lstm: state is not (2H x batch)");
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
  ws.gates.resize(4 * h, tb);
  ws.h_prev.resize(h, tb);
  ws.c_prev.resize(h, tb);
  ws.cell.resize(h, tb);
  ws.tanh_c.resize(h, tb);
  ws.out.resize(h, tb);
  // The input projection of every step at once: one GEMM over all T*B columns.
  ws.x = x;
  ws.gates.colwise() = (b_ih + b_hh);  // the GEMM accumulates onto the bias: no zero-fill pass
  add_product(products_, w_ih, ws.x, ws.gates, nullptr, ws.x16.round(products_, ws.x));
  ws.h_prev16.reserve(products_, h, tb);

  ws.w_hh.prepare(products_, w_hh, false, batch);
  const bool given = state.cols() != 0;
  const MatRef h0 = state.topRows(given ? h : 0);
  const MatRef c0 = state.bottomRows(given ? h : 0);
  // One pass per step where Eigen's passes were all packets (rl/lstm_cell.hpp); it also writes
  // the state entering the next step, so only step 0 copies one in.
  const bool fused = detail::lstm_cell_fused(h, ws.gates.data(), ws.tanh_c.data());
  for (int t = 0; t < ws.steps; ++t) {
    const Eigen::Index col = static_cast<Eigen::Index>(t) * batch;
    const Eigen::Index last = t > 0 ? col - batch : 0;  // step t - 1 (not read at t = 0)
    auto hp = ws.h_prev.middleCols(col, batch);
    auto cp = ws.c_prev.middleCols(col, batch);
    uint16_t* hp16 = ws.h_prev16.data(h, col);
    if (!fused || t == 0) {
      detail::enter_step(hp, t, h0, ws.out.middleCols(last, batch), r);
      detail::enter_step(cp, t, c0, ws.cell.middleCols(last, batch), r);
      if (hp16 != nullptr) detail::round_to_bf16(gemm_operand(hp), hp16);
    }
    auto g = ws.gates.middleCols(col, batch);
    ws.w_hh.add(hp, g, hp16);
    if (fused) {
      const bool final_step = t + 1 == ws.steps;
      const Eigen::Index next = col + batch;
      detail::lstm_cell_forward(
          h, batch, g.data(), cp.data(), final_step ? ws.cell.col(col).data() : nullptr,
          ws.tanh_c.col(col).data(), ws.out.col(col).data(),
          final_step ? nullptr : ws.h_prev.col(next).data(),
          final_step ? nullptr : ws.c_prev.col(next).data(),
          final_step || r == nullptr ? nullptr : r + next,  // past the last step: no resets
          final_step ? nullptr : ws.h_prev16.data(h, next));
      continue;
    }
    g.topRows(2 * h) = g.topRows(2 * h).array().logistic();  // i, f
    g.middleRows(2 * h, h) = g.middleRows(2 * h, h).array().tanh();
    g.bottomRows(h) = g.bottomRows(h).array().logistic();  // o
    auto c = ws.cell.middleCols(col, batch);
    c = g.topRows(h).array() * g.middleRows(2 * h, h).array() +
        g.middleRows(h, h).array() * cp.array();
    auto tc = ws.tanh_c.middleCols(col, batch);
    tc = c.array().tanh();
    ws.out.middleCols(col, batch) = g.bottomRows(h).array() * tc.array();
  }
  return ws.out;
}

void Lstm::final_state(const Workspace& ws, Eigen::Ref<Eigen::MatrixXf> state) const {
  const Eigen::Index col = static_cast<Eigen::Index>(ws.steps - 1) * ws.batch;
  state.topRows(hidden_) = ws.out.middleCols(col, ws.batch);
  state.bottomRows(hidden_) = ws.cell.middleCols(col, ws.batch);
}

void Lstm::backward(const float* params, Workspace& ws, const MatRef& dout, float* grad,
                    Eigen::MatrixXf* dx, Eigen::MatrixXf* dstate) const {
  const int h = hidden_;
  const int batch = ws.batch;
  const Eigen::Index tb = static_cast<Eigen::Index>(ws.steps) * batch;
  const uint8_t* r = ws.reset.empty() ? nullptr : ws.reset.data();
  const auto w_ih = weights_.w_ih(params);
  const auto w_hh = weights_.w_hh(params);
  ws.dgates.resize(4 * h, tb);
  ws.dh.setZero(h, batch);  // gradient arriving at h_t from step t + 1
  ws.dc.setZero(h, batch);  // ... and at c_t
  ws.w_hh_t.prepare(products_, w_hh, true, batch);
  ws.dgates16.reserve(products_, 4 * h, tb);
  const bool fused = detail::lstm_cell_fused(h, ws.gates.data(), ws.tanh_c.data());
  for (int t = ws.steps - 1; t >= 0; --t) {
    const Eigen::Index col = static_cast<Eigen::Index>(t) * batch;
    if (fused) {  // one pass (rl/lstm_cell.hpp), the same arithmetic as the passes below
      const auto dg_t = ws.dgates.middleCols(col, batch);
      uint16_t* dg16 = ws.dgates16.data(4 * h, col);
      detail::lstm_cell_backward(h, batch, ws.gates.col(col).data(), ws.tanh_c.col(col).data(),
                                 ws.c_prev.col(col).data(), ws.dh.data(), dout.col(col).data(),
                                 dout.outerStride(), ws.dc.data(), r != nullptr ? r + col : nullptr,
                                 ws.dgates.col(col).data(), dg16);
      ws.w_hh_t.set(dg_t, ws.dh, dg16);
      detail::cut_at_resets(ws.dh, t, r);
      continue;
    }
    const auto g = ws.gates.middleCols(col, batch).array();
    const auto i = g.topRows(h), f = g.middleRows(h, h), gg = g.middleRows(2 * h, h),
               o = g.bottomRows(h);
    const auto tc = ws.tanh_c.middleCols(col, batch).array();
    const auto cp = ws.c_prev.middleCols(col, batch).array();
    // h_t = o tanh(c_t): d/do = tanh(c_t), d/dc_t = o (1 - tanh^2).
    ws.dh += dout.middleCols(col, batch);
    ws.dc.array() += ws.dh.array() * o * (1.0f - tc.square());
    auto dg = ws.dgates.middleCols(col, batch).array();
    dg.topRows(h) = ws.dc.array() * gg * i * (1.0f - i);                 // through sigmoid(i)
    dg.middleRows(h, h) = ws.dc.array() * cp * f * (1.0f - f);           // through sigmoid(f)
    dg.middleRows(2 * h, h) = ws.dc.array() * i * (1.0f - gg.square());  // through tanh(g)
    dg.bottomRows(h) = ws.dh.array() * tc * o * (1.0f - o);              // through sigmoid(o)
    // To the state entering step t; a reset there cut it off.
    ws.dc.array() *= f;
    const auto dg_t = ws.dgates.middleCols(col, batch);
    uint16_t* dg16 = ws.dgates16.data(4 * h, col);
    if (dg16 != nullptr) detail::round_to_bf16(gemm_operand(dg_t), dg16);
    ws.w_hh_t.set(dg_t, ws.dh, dg16);
    detail::cut_at_resets(ws.dh, t, r);
    detail::cut_at_resets(ws.dc, t, r);
  }
  if (dstate != nullptr) {
    dstate->resize(2 * h, batch);
    dstate->topRows(h) = ws.dh;
    dstate->bottomRows(h) = ws.dc;
  }
  // Parameter gradients of all steps: three GEMMs over T*B columns.
  auto gw_ih = weights_.w_ih(grad);
  auto gw_hh = weights_.w_hh(grad);
  const uint16_t* dg16 = ws.dgates16.data();
  add_product_abt(products_, ws.dgates, ws.x, gw_ih, dg16, ws.x16.data());
  add_product_abt(products_, ws.dgates, ws.h_prev, gw_hh, dg16, ws.h_prev16.data());
  ws.db = ws.dgates.rowwise().sum();
  weights_.b_ih(grad) += ws.db;
  weights_.b_hh(grad) += ws.db;
  if (dx != nullptr) {
    dx->resize(in_, tb);
    set_product_atb(products_, w_ih, ws.dgates, *dx, nullptr, dg16);
  }
}

}  // namespace ogmp::rl
