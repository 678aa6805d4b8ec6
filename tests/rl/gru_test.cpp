#include "rl/gru.hpp"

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

TEST_CASE("GRU step matches the equations worked by hand", "[rl][gru]") {
  ParameterSet params;
  Gru gru(params, 1, 1);
  // Layout: W_ih (r, z, n), W_hh (r, z, n), b_ih, b_hh.
  const float w_ih[3] = {0.5f, -0.3f, 0.8f}, w_hh[3] = {0.1f, 0.4f, -0.6f};
  const float b_ih[3] = {0.05f, -0.1f, 0.2f}, b_hh[3] = {-0.02f, 0.03f, 0.1f};
  for (int k = 0; k < 3; ++k) {
    params.data()[k] = w_ih[k];
    params.data()[3 + k] = w_hh[k];
    params.data()[6 + k] = b_ih[k];
    params.data()[9 + k] = b_hh[k];
  }
  Eigen::MatrixXf x(1, 2);
  x << 0.7f, -1.2f;
  Eigen::MatrixXf state(1, 1);
  state << 0.25f;
  Gru::Workspace ws;
  const Eigen::MatrixXf out = gru.forward(params.data(), x, 1, state, nullptr, ws);
  double h = 0.25;
  for (int t = 0; t < 2; ++t) {
    const double r = sigmoid(w_ih[0] * x(0, t) + b_ih[0] + w_hh[0] * h + b_hh[0]);
    const double z = sigmoid(w_ih[1] * x(0, t) + b_ih[1] + w_hh[1] * h + b_hh[1]);
    const double n = std::tanh(w_ih[2] * x(0, t) + b_ih[2] + r * (w_hh[2] * h + b_hh[2]));
    h = (1 - z) * n + z * h;
    CHECK(out(0, t) == Approx(h).margin(1e-6));
  }
}

TEST_CASE("GRU gradients through time match finite differences, with resets", "[rl][gru]") {
  test::check_recurrent_gradients<Gru>(3, 4);
}

TEST_CASE("GRU reset inside a sequence equals a fresh start", "[rl][gru]") {
  test::check_reset_equals_fresh_start<Gru>(3, 5);
}
