#include "rl/trajectories.hpp"

#include <catch2/catch.hpp>

#include "rl/lstm.hpp"
#include "tests/rl/recurrent_check.hpp"

using namespace ogmp;
using namespace ogmp::rl;

namespace {

// T = 4 steps, N = 3 envs; value of sample (t, e) = 10 e + t, in column t*N + e.
//   env 0: done at t = 1            -> trajectories [0, 1], [2, 3]
//   env 1: no done                  -> [0, 3]
//   env 2: done at t = 0 and t = 3  -> [0], [1, 3]
constexpr int kT = 4, kN = 3;

Mask example_dones() {
  Mask d = Mask::Zero(kT * kN);
  d[1 * kN + 0] = 1;
  d[0 * kN + 2] = 1;
  d[3 * kN + 2] = 1;
  return d;
}

Eigen::MatrixXf example_values() {
  Eigen::MatrixXf v(1, kT * kN);
  for (int t = 0; t < kT; ++t)
    for (int e = 0; e < kN; ++e) v(0, t * kN + e) = static_cast<float>(10 * e + t);
  return v;
}

}  // namespace

TEST_CASE("trajectories are split at dones, padded and masked as rsl_rl does",
          "[rl][trajectories]") {
  const Trajectories tr = split_trajectories(example_dones(), kT, kN, 0, kN);
  REQUIRE(tr.count() == 5);
  CHECK(tr.env == std::vector<int>{0, 0, 1, 2, 2});
  CHECK(tr.start == std::vector<int>{0, 2, 0, 0, 1});
  CHECK(tr.length == std::vector<int>{2, 2, 4, 1, 3});
  // masks (t*K + k): row t lists the 5 trajectories.
  const int expected_masks[kT][5] = {
      {1, 1, 1, 1, 1}, {1, 1, 1, 0, 1}, {0, 0, 1, 0, 1}, {0, 0, 1, 0, 0}};
  for (int t = 0; t < kT; ++t)
    for (int k = 0; k < 5; ++k) CHECK(tr.masks[t * 5 + k] == expected_masks[t][k]);

  Eigen::MatrixXf padded;
  pad_trajectories(example_values(), tr, padded);
  // Trajectory k's values by step, 0 where padded.
  const float expected[kT][5] = {
      {0, 2, 10, 20, 21}, {1, 3, 11, 0, 22}, {0, 0, 12, 0, 23}, {0, 0, 13, 0, 0}};
  for (int t = 0; t < kT; ++t)
    for (int k = 0; k < 5; ++k) CHECK(padded(0, t * 5 + k) == expected[t][k]);

  // Initial states: the stored state at each trajectory's first step.
  Eigen::MatrixXf init;
  trajectory_initial_states(example_values(), tr, init);
  CHECK(init(0, 0) == 0.0f);
  CHECK(init(0, 1) == 2.0f);
  CHECK(init(0, 2) == 10.0f);
  CHECK(init(0, 3) == 20.0f);
  CHECK(init(0, 4) == 21.0f);

  Eigen::MatrixXf back;
  unpad_trajectories(padded, tr, back);
  CHECK(back == example_values());
}

TEST_CASE("a minibatch of whole envs splits only its own envs", "[rl][trajectories]") {
  const Trajectories tr = split_trajectories(example_dones(), kT, kN, 1, 2);
  CHECK(tr.env == std::vector<int>{1, 2, 2});
  Eigen::MatrixXf padded, back;
  pad_trajectories(example_values(), tr, padded);
  unpad_trajectories(padded, tr, back);
  REQUIRE(back.cols() == kT * 2);
  for (int t = 0; t < kT; ++t) {
    CHECK(back(0, t * 2 + 0) == 10.0f + t);
    CHECK(back(0, t * 2 + 1) == 20.0f + t);
  }
  CHECK_THROWS_WITH(split_trajectories(example_dones(), kT, kN, 2, 2),
                    Catch::Contains("env range"));
}

TEST_CASE("the update's reset-masked BPTT equals rsl_rl's split-pad-unpad",
          "[rl][trajectories][lstm]") {
  // The learner runs the memory over env columns with resets after dones. rsl_rl instead runs it
  // over padded trajectories starting from the stored states. With the rollout's rule (the state
  // stored after a done is zero) both give the same outputs and the same gradients.
  ParameterSet params;
  Lstm lstm(params, 2, 3);
  Rng rng(4, 4);
  lstm.init(params.data(), rng);
  const Mask dones = example_dones();
  const Eigen::MatrixXf x = test::random_matrix(2, kT * kN, rng);
  Eigen::MatrixXf stored = test::random_matrix(lstm.state_rows(), kT * kN, rng);
  std::vector<uint8_t> reset(kT * kN, 0);
  for (int t = 1; t < kT; ++t)
    for (int e = 0; e < kN; ++e) {
      if (dones[(t - 1) * kN + e]) {
        reset[t * kN + e] = 1;
        stored.col(t * kN + e).setZero();
      }
    }
  const Eigen::MatrixXf dout = test::random_matrix(3, kT * kN, rng);

  Lstm::Workspace ws_env;
  const Eigen::MatrixXf by_env =
      lstm.forward(params.data(), x, kN, stored.leftCols(kN), reset.data(), ws_env);
  Eigen::VectorXf grad_env = Eigen::VectorXf::Zero(params.size());
  lstm.backward(params.data(), ws_env, dout, grad_env.data(), nullptr, nullptr);

  const Trajectories tr = split_trajectories(dones, kT, kN, 0, kN);
  Eigen::MatrixXf xp, init, out, dpad;
  pad_trajectories(x, tr, xp);
  trajectory_initial_states(stored, tr, init);
  Lstm::Workspace ws_tr;
  const Eigen::MatrixXf padded_out =
      lstm.forward(params.data(), xp, tr.count(), init, nullptr, ws_tr);
  unpad_trajectories(padded_out, tr, out);
  CHECK((out - by_env).cwiseAbs().maxCoeff() < 1e-6f);
  pad_trajectories(dout, tr, dpad);  // the loss gives padded steps a zero gradient
  Eigen::VectorXf grad_tr = Eigen::VectorXf::Zero(params.size());
  lstm.backward(params.data(), ws_tr, dpad, grad_tr.data(), nullptr, nullptr);
  CHECK((grad_tr - grad_env).cwiseAbs().maxCoeff() < 1e-5f);
}
