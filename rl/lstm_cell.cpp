#include "rl/lstm_cell.hpp"

#include <cstdint>

#include "rl/bf16_rounding.hpp"
#include "rl/packet_lanes.hpp"

namespace ogmp::rl::detail {
namespace {

using lanes::In;
using lanes::kLanes;
using lanes::Lane;
using lanes::Out;

void round_column(const float* src, Eigen::Index n, uint16_t* out) {
  rl::round_to_bf16(GemmOperand{src, n, 1, n}, out);
}

}  // namespace

bool lstm_cell_fused(int h, const float* gates, const float* tanh_c) {
  // With H a multiple of the packet width and aligned storage, every gate block, every column of
  // it and every step's tanh(c) block starts on a packet boundary and spans whole packets: the
  // separate passes computed each element with packets, as the kernels below do.
  return kLanes > 1 && h % kLanes == 0 && lanes::packet_aligned(gates) &&
         lanes::packet_aligned(tanh_c);
}

void lstm_cell_forward(int h, int batch, float* g, const float* cp, float* c, float* tc, float* out,
                       float* next_h, float* next_c, const uint8_t* next_reset,
                       uint16_t* next_h16) {
  const Eigen::Index hh = h;
  for (int b = 0; b < batch; ++b) {
    float* gb = g + 4 * hh * b;
    const Eigen::Index s = hh * b;  // column b of the H x B matrices
    const bool zero_next = next_h != nullptr && next_reset != nullptr && next_reset[b] != 0;
    for (Eigen::Index r = 0; r < hh; r += kLanes) {
      Out i(gb + r), f(gb + hh + r), gg(gb + 2 * hh + r), o(gb + 3 * hh + r);
      i = i.logistic();
      f = f.logistic();
      gg = gg.tanh();
      o = o.logistic();
      const Lane cv = i * gg + f * In(cp + s + r);  // c_t = sigmoid(f) c_{t-1} + sigmoid(i) tanh(g)
      const Lane tv = cv.tanh();
      const Lane hv = o * tv;
      if (c != nullptr) Out(c + s + r) = cv;
      Out(tc + s + r) = tv;
      Out(out + s + r) = hv;
      if (next_h == nullptr) continue;
      if (zero_next) {
        Out(next_h + s + r).setZero();
        Out(next_c + s + r).setZero();
      } else {
        Out(next_h + s + r) = hv;
        Out(next_c + s + r) = cv;
      }
    }
    if (next_h16 != nullptr) round_column(next_h + s, hh, next_h16 + s);
  }
}

void lstm_cell_backward(int h, int batch, const float* g, const float* tc, const float* cp,
                        const float* dh, const float* dout, Eigen::Index dout_stride, float* dc,
                        const uint8_t* reset, float* dg, uint16_t* dg16) {
  const Eigen::Index hh = h;
  for (int b = 0; b < batch; ++b) {
    const float* gb = g + 4 * hh * b;
    float* dgb = dg + 4 * hh * b;
    const float* db = dout + dout_stride * b;
    const Eigen::Index s = hh * b;
    const bool cut = reset != nullptr && reset[b] != 0;
    for (Eigen::Index r = 0; r < hh; r += kLanes) {
      const In i(gb + r), f(gb + hh + r), gg(gb + 2 * hh + r), o(gb + 3 * hh + r);
      const In tcv(tc + s + r), cpv(cp + s + r);
      const Lane dhv = In(dh + s + r) + In(db + r);
      Out dcv(dc + s + r);
      // h_t = o tanh(c_t): d/do = tanh(c_t), d/dc_t = o (1 - tanh^2).
      dcv += dhv * o * (1.0f - tcv.square());
      Out(dgb + r) = dcv * gg * i * (1.0f - i);                // through sigmoid(i)
      Out(dgb + hh + r) = dcv * cpv * f * (1.0f - f);          // through sigmoid(f)
      Out(dgb + 2 * hh + r) = dcv * i * (1.0f - gg.square());  // through tanh(g)
      Out(dgb + 3 * hh + r) = dhv * tcv * o * (1.0f - o);      // through sigmoid(o)
      // To the cell entering step t; a reset there cut it off.
      if (cut)
        dcv.setZero();
      else
        dcv *= f;
    }
    if (dg16 != nullptr) round_column(dgb, 4 * hh, dg16 + 4 * hh * b);
  }
}

}  // namespace ogmp::rl::detail
