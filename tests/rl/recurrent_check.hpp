#pragma once
// Finite-difference checks shared by the LSTM and GRU tests: a loss over every step of a
// [T x B] batch with resets inside the sequences, differentiated with respect to the
// parameters, the inputs and the initial states.
#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "common/rng.hpp"
#include "rl/learner_products.hpp"
#include "tests/rl/gradient_check.hpp"

namespace ogmp::test {

// Layer is Lstm or Gru. T = 5 steps, B = 3 sequences; sequence 0 is reset before step 2,
// sequence 2 before steps 1 and 4; sequence 1 runs through. `products`: Eigen or oneDNN.
template <typename Layer>
void check_recurrent_gradients(int in, int hidden, const rl::LearnerProducts& products = {}) {
  constexpr int kSteps = 5, kBatch = 3;
  rl::ParameterSet params;
  Layer layer(params, in, hidden);
  layer.set_products(products);
  Rng rng(7, 2);
  layer.init(params.data(), rng);
  Eigen::MatrixXf x = random_matrix(in, kSteps * kBatch, rng);
  Eigen::MatrixXf state = random_matrix(layer.state_rows(), kBatch, rng, 0.5f);
  std::vector<uint8_t> reset(kSteps * kBatch, 0);
  reset[2 * kBatch + 0] = 1;
  reset[1 * kBatch + 2] = 1;
  reset[4 * kBatch + 2] = 1;
  const Eigen::MatrixXf c = random_matrix(hidden, kSteps * kBatch, rng);
  // loss = sum(c .* h) + 1/2 sum(h^2) over every step of every sequence.
  auto loss = [&] {
    typename Layer::Workspace w;
    const Eigen::MatrixXf& out = layer.forward(params.data(), x, kBatch, state, reset.data(), w);
    return static_cast<double>((out.array() * c.array()).sum() + 0.5 * out.array().square().sum());
  };
  typename Layer::Workspace ws;
  const Eigen::MatrixXf out = layer.forward(params.data(), x, kBatch, state, reset.data(), ws);
  const Eigen::MatrixXf dout = c + out;
  Eigen::VectorXf grad = Eigen::VectorXf::Zero(params.size());
  Eigen::MatrixXf dx, dstate;
  layer.backward(params.data(), ws, dout, grad.data(), &dx, &dstate);

  SECTION("parameters") {
    check_gradient(params.values(), loss, grad);
  }
  SECTION("inputs") {
    Eigen::VectorXf xv = Eigen::Map<Eigen::VectorXf>(x.data(), x.size());
    auto loss_x = [&] {
      x = Eigen::Map<Eigen::MatrixXf>(xv.data(), in, kSteps * kBatch);
      return loss();
    };
    check_gradient(xv, loss_x, Eigen::Map<const Eigen::VectorXf>(dx.data(), dx.size()));
  }
  SECTION("initial states") {
    Eigen::VectorXf sv = Eigen::Map<Eigen::VectorXf>(state.data(), state.size());
    auto loss_s = [&] {
      state = Eigen::Map<Eigen::MatrixXf>(sv.data(), layer.state_rows(), kBatch);
      return loss();
    };
    const Eigen::VectorXf ds = Eigen::Map<const Eigen::VectorXf>(dstate.data(), dstate.size());
    check_gradient(sv, loss_s, ds);
    // Sequence 2 was reset before step 1, so only its step 0 sees the initial state; sequence 1
    // was never reset and depends on it throughout.
    CHECK(dstate.col(1).cwiseAbs().maxCoeff() > 0.0f);
  }
}

// A reset inside a sequence gives the same outputs as starting a new sequence from zero there.
template <typename Layer>
void check_reset_equals_fresh_start(int in, int hidden) {
  constexpr int kSteps = 6, kCut = 2;
  rl::ParameterSet params;
  Layer layer(params, in, hidden);
  Rng rng(3, 4);
  layer.init(params.data(), rng);
  const Eigen::MatrixXf x = random_matrix(in, kSteps, rng);
  const Eigen::MatrixXf state = random_matrix(layer.state_rows(), 1, rng);
  std::vector<uint8_t> reset(kSteps, 0);
  reset[kCut] = 1;
  typename Layer::Workspace a, b;
  const Eigen::MatrixXf whole = layer.forward(params.data(), x, 1, state, reset.data(), a);
  const Eigen::MatrixXf tail =
      layer.forward(params.data(), x.rightCols(kSteps - kCut), 1, Eigen::MatrixXf(), nullptr, b);
  CHECK((whole.rightCols(kSteps - kCut) - tail).cwiseAbs().maxCoeff() == 0.0f);
  // Before the cut the outputs do depend on the initial state.
  typename Layer::Workspace z;
  const Eigen::MatrixXf from_zero =
      layer.forward(params.data(), x, 1, Eigen::MatrixXf(), reset.data(), z);
  CHECK((whole.leftCols(kCut) - from_zero.leftCols(kCut)).cwiseAbs().maxCoeff() > 1e-4f);
}

}  // namespace ogmp::test
