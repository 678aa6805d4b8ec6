// The one-pass LSTM step kernels (rl/lstm_cell.hpp) against the separate Eigen passes they
// replace, written out here as rl/lstm.cpp runs them where the kernels do not apply: bit for
// bit, on pre-activations that reach every branch of Eigen's logistic and tanh (below -9, where
// the logistic switches to exp; tiny, where tanh returns x; beyond the clamps), with resets.
#include "rl/lstm_cell.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <random>
#include <vector>

#include "rl/bf16_rounding.hpp"

using namespace ogmp::rl;

namespace {

using Mat = Eigen::MatrixXf;

// Pre-activations of every magnitude the gates meet, and some they should not.
Mat gate_inputs(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal(0.0f, 3.0f);
  std::uniform_int_distribution<int> kind(0, 9);
  Mat m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) {
      switch (kind(rng)) {
        case 0:
          m(i, j) = -9.0f - std::abs(normal(rng)) * 4.0f;  // the logistic's exp branch
          break;
        case 1:
          m(i, j) = 1e-4f * normal(rng);  // tanh's tiny branch
          break;
        case 2:
          m(i, j) = 20.0f * normal(rng);  // past the clamps
          break;
        default:
          m(i, j) = normal(rng);
      }
    }
  }
  return m;
}

bool same_bits(const Mat& a, const Mat& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<size_t>(a.size())) == 0;
}

bool same_bits(const std::vector<uint16_t>& a, const std::vector<uint16_t>& b) {
  return a == b;
}

// Eigen's separate passes of one forward step, on step t's columns of T-step matrices (the
// addresses decide which elements Eigen computes with packets, so they are those of the layer).
void reference_forward(int h, Eigen::Index col, Eigen::Index batch, Mat& gates, const Mat& c_prev,
                       Mat& cell, Mat& tanh_c, Mat& out) {
  auto g = gates.middleCols(col, batch);
  const auto cp = c_prev.middleCols(col, batch);
  g.topRows(2 * h) = g.topRows(2 * h).array().logistic();
  g.middleRows(2 * h, h) = g.middleRows(2 * h, h).array().tanh();
  g.bottomRows(h) = g.bottomRows(h).array().logistic();
  auto c = cell.middleCols(col, batch);
  c = g.topRows(h).array() * g.middleRows(2 * h, h).array() +
      g.middleRows(h, h).array() * cp.array();
  auto tc = tanh_c.middleCols(col, batch);
  tc = c.array().tanh();
  out.middleCols(col, batch) = g.bottomRows(h).array() * tc.array();
}

void reference_backward(int h, Eigen::Index col, Eigen::Index batch, const Mat& gates,
                        const Mat& tanh_c, const Mat& c_prev, Mat& dh, const Mat& dout, Mat& dc,
                        const uint8_t* reset, Mat& dgates) {
  const auto g = gates.middleCols(col, batch).array();
  const auto i = g.topRows(h), f = g.middleRows(h, h), gg = g.middleRows(2 * h, h),
             o = g.bottomRows(h);
  const auto tc = tanh_c.middleCols(col, batch).array();
  const auto cp = c_prev.middleCols(col, batch).array();
  dh += dout.middleCols(col, batch);
  dc.array() += dh.array() * o * (1.0f - tc.square());
  auto dg = dgates.middleCols(col, batch).array();
  dg.topRows(h) = dc.array() * gg * i * (1.0f - i);
  dg.middleRows(h, h) = dc.array() * cp * f * (1.0f - f);
  dg.middleRows(2 * h, h) = dc.array() * i * (1.0f - gg.square());
  dg.bottomRows(h) = dh.array() * tc * o * (1.0f - o);
  dc.array() *= f;
  for (Eigen::Index b = 0; b < batch; ++b) {
    if (reset[b]) dc.col(b).setZero();
  }
}

std::vector<uint16_t> rounded(const float* p, Eigen::Index n) {
  std::vector<uint16_t> out(static_cast<size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) out[static_cast<size_t>(k)] = to_bf16(p[k]);
  return out;
}

}  // namespace

TEST_CASE("one-pass LSTM steps give the bits of Eigen's separate passes", "[rl][lstm]") {
  const int h = GENERATE(16, 32, 128);
  const Eigen::Index batch = GENERATE(1, 3, 64);
  const Eigen::Index steps = 3, tb = steps * batch;
  CAPTURE(h, batch);
  const Mat pre = gate_inputs(4 * h, tb, static_cast<unsigned>(h * 100 + batch));
  const Mat c_in = gate_inputs(h, tb, 7) * 0.5f;
  std::vector<uint8_t> reset(static_cast<size_t>(tb), 0);
  for (Eigen::Index k = 0; k < tb; k += 2) reset[static_cast<size_t>(k)] = 1;
  const Eigen::Index t = 1, col = t * batch, next = col + batch;

  Mat gates = pre, cell = Mat::Zero(h, tb), tanh_c = Mat::Zero(h, tb), out = Mat::Zero(h, tb);
  REQUIRE(detail::lstm_cell_fused(h, gates.data(), tanh_c.data()));
  reference_forward(h, col, batch, gates, c_in, cell, tanh_c, out);

  Mat gates2 = pre, cell2 = Mat::Zero(h, tb), tanh_c2 = Mat::Zero(h, tb), out2 = Mat::Zero(h, tb);
  Mat h_prev2 = Mat::Constant(h, tb, 5.0f), c_prev2 = Mat::Constant(h, tb, 5.0f);
  std::vector<uint16_t> h16(static_cast<size_t>(h * tb), 0);
  detail::lstm_cell_forward(h, static_cast<int>(batch), gates2.col(col).data(),
                            c_in.col(col).data(), cell2.col(col).data(), tanh_c2.col(col).data(),
                            out2.col(col).data(), h_prev2.col(next).data(),
                            c_prev2.col(next).data(), reset.data() + next, h16.data() + h * next);
  CHECK(same_bits(gates, gates2));
  CHECK(same_bits(cell, cell2));
  CHECK(same_bits(tanh_c, tanh_c2));
  CHECK(same_bits(out, out2));
  // The state entering the next step: h_t and c_t, zero where that step resets.
  Mat h_next = out.middleCols(col, batch), c_next = cell.middleCols(col, batch);
  for (Eigen::Index b = 0; b < batch; ++b) {
    if (reset[static_cast<size_t>(next + b)]) {
      h_next.col(b).setZero();
      c_next.col(b).setZero();
    }
  }
  CHECK(same_bits(h_next, Mat(h_prev2.middleCols(next, batch))));
  CHECK(same_bits(c_next, Mat(c_prev2.middleCols(next, batch))));
  CHECK(same_bits(rounded(h_next.data(), h_next.size()),
                  std::vector<uint16_t>(h16.begin() + h * next, h16.begin() + h * (next + batch))));

  // Backward through the same step, from gradients of every size.
  const Mat dout = gate_inputs(h, tb, 11);
  const Mat dh0 = gate_inputs(h, batch, 12), dc0 = gate_inputs(h, batch, 13);
  Mat dh = dh0, dc = dc0, dgates = Mat::Zero(4 * h, tb);
  reference_backward(h, col, batch, gates, tanh_c, c_in, dh, dout, dc, reset.data() + col, dgates);
  Mat dc2 = dc0, dgates2 = Mat::Zero(4 * h, tb);
  std::vector<uint16_t> dg16(static_cast<size_t>(4 * h * tb), 0);
  detail::lstm_cell_backward(
      h, static_cast<int>(batch), gates.col(col).data(), tanh_c.col(col).data(),
      c_in.col(col).data(), dh0.data(), dout.col(col).data(), dout.outerStride(), dc2.data(),
      reset.data() + col, dgates2.col(col).data(), dg16.data() + 4 * h * col);
  CHECK(same_bits(dgates, dgates2));
  CHECK(same_bits(dc, dc2));
  const Mat dg_t = dgates.middleCols(col, batch);
  CHECK(same_bits(
      rounded(dg_t.data(), dg_t.size()),
      std::vector<uint16_t>(dg16.begin() + 4 * h * col, dg16.begin() + 4 * h * (col + batch))));
}

TEST_CASE("one-pass LSTM steps are not used where Eigen's passes mix packets and scalars",
          "[rl][lstm]") {
  // H = 18 and 3 are no multiple of any packet width (4, 8 or 16 floats: the build's instruction
  // set decides; H = 20 is whole SSE packets, so it is fused in a build for the baseline ISA).
  Mat gates(4 * 18, 8), tanh_c(18, 8);
  CHECK_FALSE(detail::lstm_cell_fused(18, gates.data(), tanh_c.data()));
  CHECK_FALSE(detail::lstm_cell_fused(3, gates.data(), tanh_c.data()));
  Mat big(4 * 32, 9), tc(32, 9);
  CHECK(detail::lstm_cell_fused(32, big.data(), tc.data()));
  CHECK_FALSE(detail::lstm_cell_fused(32, big.data() + 1, tc.data()));  // not packet-aligned
}
