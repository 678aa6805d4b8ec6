#pragma once
// The MLP's finite-difference check, shared by mlp_test.cpp (Eigen's products) and
// onednn_gemm_test.cpp (oneDNN's): a 4 -> [8, 6] -> 3 ELU network on 7 samples, the loss
// sum(c .* y) + 1/2 sum(y^2), differentiated with respect to the parameters and the inputs.
#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "common/rng.hpp"
#include "rl/learner_products.hpp"
#include "rl/mlp.hpp"
#include "tests/rl/gradient_check.hpp"

namespace ogmp::test {

inline void check_mlp_gradients(const rl::LearnerProducts& products = {}) {
  rl::ParameterSet params;
  rl::Mlp mlp(params, 4, {8, 6}, 3);
  mlp.set_products(products);
  Rng rng(2, 3);
  mlp.init(params.data(), rng);
  Eigen::MatrixXf x = random_matrix(4, 7, rng);
  const Eigen::MatrixXf c = random_matrix(3, 7, rng);
  auto loss = [&] {
    rl::Mlp::Workspace w;
    const Eigen::MatrixXf& out = mlp.forward(params.data(), x, w);
    return static_cast<double>((out.array() * c.array()).sum() + 0.5 * out.array().square().sum());
  };
  rl::Mlp::Workspace ws;
  const Eigen::MatrixXf out = mlp.forward(params.data(), x, ws);
  const Eigen::MatrixXf dout = c + out;
  Eigen::VectorXf grad = Eigen::VectorXf::Zero(params.size());
  Eigen::MatrixXf dx;
  mlp.backward(params.data(), ws, dout, grad.data(), &dx);
  check_gradient(params.values(), loss, grad);

  // Input gradient: x as the parameter vector.
  Eigen::VectorXf xv = Eigen::Map<Eigen::VectorXf>(x.data(), x.size());
  auto loss_x = [&] {
    x = Eigen::Map<Eigen::MatrixXf>(xv.data(), 4, 7);
    return loss();
  };
  check_gradient(xv, loss_x, Eigen::Map<const Eigen::VectorXf>(dx.data(), dx.size()));
}

}  // namespace ogmp::test
