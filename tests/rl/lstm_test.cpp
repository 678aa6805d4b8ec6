#include "rl/lstm.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/rl/recurrent_check.hpp"

using namespace ogmp;
using namespace ogmp::rl;

namespace {
double sigmoid(double v) {
  return 1.0 / (1.0 + std::exp(-v));
}
}  // namespace

TEST_CASE("LSTM step matches the equations worked by hand", "[rl][lstm]") {
  // One unit, one input: gate pre-activations are w_ih x + w_hh h + b_ih + b_hh per gate.
  ParameterSet params;
  Lstm lstm(params, 1, 1);
  // Layout: W_ih (i, f, g, o), W_hh (i, f, g, o), b_ih, b_hh.
  const float w_ih[4] = {0.5f, -0.3f, 0.8f, 0.2f}, w_hh[4] = {0.1f, 0.4f, -0.6f, 0.3f};
  for (int k = 0; k < 4; ++k) {
    params.data()[k] = w_ih[k];
    params.data()[4 + k] = w_hh[k];
    params.data()[8 + k] = 0.05f * k;
    params.data()[12 + k] = -0.02f;
  }
  Eigen::MatrixXf x(1, 2);
  x << 0.7f, -1.2f;
  Eigen::MatrixXf state(2, 1);
  state << 0.25f, -0.5f;  // h0, c0
  Lstm::Workspace ws;
  const Eigen::MatrixXf out = lstm.forward(params.data(), x, 1, state, nullptr, ws);
  double h = 0.25, c = -0.5;
  for (int t = 0; t < 2; ++t) {
    double pre[4];
    for (int k = 0; k < 4; ++k) pre[k] = w_ih[k] * x(0, t) + w_hh[k] * h + 0.05 * k - 0.02;
    c = sigmoid(pre[1]) * c + sigmoid(pre[0]) * std::tanh(pre[2]);
    h = sigmoid(pre[3]) * std::tanh(c);
    CHECK(out(0, t) == Approx(h).margin(1e-6));
  }
  Eigen::MatrixXf last(2, 1);
  lstm.final_state(ws, last);
  CHECK(last(0, 0) == Approx(h).margin(1e-6));
  CHECK(last(1, 0) == Approx(c).margin(1e-6));
}

TEST_CASE("LSTM gradients through time match finite differences, with resets", "[rl][lstm]") {
  test::check_recurrent_gradients<Lstm>(3, 4);
}

TEST_CASE("LSTM reset inside a sequence equals a fresh start", "[rl][lstm]") {
  test::check_reset_equals_fresh_start<Lstm>(3, 5);
}
