#include "rl/mlp.hpp"

#include <catch2/catch.hpp>

#include "rl/gemm_blocking.hpp"
#include "tests/rl/gradient_check.hpp"
#include "tests/rl/mlp_check.hpp"

using namespace ogmp;
using namespace ogmp::rl;

using test::random_matrix;

TEST_CASE("linear layer computes Wx + b and its gradients", "[rl][linear]") {
  ParameterSet params;
  Linear layer(params, 3, 2);
  Rng rng(1, 1);
  layer.init(params.data(), rng);
  const Eigen::MatrixXf x = random_matrix(3, 5, rng);
  Eigen::MatrixXf y;
  layer.forward(params.data(), x, y);
  const Eigen::Map<const Eigen::MatrixXf> w(params.data() + layer.weight_offset(), 2, 3);
  const Eigen::Map<const Eigen::VectorXf> b(params.data() + layer.bias_offset(), 2);
  CHECK((y - ((w * x).colwise() + b)).cwiseAbs().maxCoeff() < 1e-6f);

  // Loss = sum(c .* y) has dL/dy = c.
  const Eigen::MatrixXf c = random_matrix(2, 5, rng);
  auto loss = [&] {
    Eigen::MatrixXf out;
    layer.forward(params.data(), x, out);
    return static_cast<double>((out.array() * c.array()).sum());
  };
  Eigen::VectorXf grad = Eigen::VectorXf::Zero(params.size());
  Eigen::MatrixXf dx;
  layer.backward(params.data(), x, c, grad.data(), &dx);
  test::check_gradient(params.values(), loss, grad);
  CHECK((dx - w.transpose() * c).cwiseAbs().maxCoeff() < 1e-5f);
}

TEST_CASE("ELU and its derivative", "[rl][elu]") {
  CHECK(elu(2.0f) == 2.0f);
  CHECK(elu(0.0f) == 0.0f);
  CHECK(elu(-1.0f) == Approx(std::exp(-1.0) - 1.0));
  // Finite differences of ELU through a one-layer-hidden MLP are checked below; here the
  // output-based derivative used in backward: 1 for y > 0, y + 1 = exp(x) otherwise.
  const float x = -0.7f;
  CHECK(elu(x) + 1.0f == Approx(std::exp(x)));
}

TEST_CASE("MLP gradients match finite differences (parameters and inputs)", "[rl][mlp]") {
  test::check_mlp_gradients();
}

TEST_CASE("the vectorised ELU agrees with the scalar one", "[rl][mlp][elu]") {
  ParameterSet pa, pb;
  Mlp scalar(pa, 4, {16, 8}, 3), simd(pb, 4, {16, 8}, 3, /*vectorized_elu=*/true);
  Rng rng(9, 1);
  scalar.init(pa.data(), rng);
  pb.values() = pa.values();
  const Eigen::MatrixXf x = 3.0f * random_matrix(4, 33, rng);  // both signs, large magnitudes
  Mlp::Workspace wa, wb;
  const Eigen::MatrixXf ya = scalar.forward(pa.data(), x, wa);
  const Eigen::MatrixXf yb = simd.forward(pb.data(), x, wb);
  CHECK((ya - yb).cwiseAbs().maxCoeff() < 1e-5f);
}

TEST_CASE("network layers pin Eigen's GEMM blocking to fixed cache sizes", "[rl][linear]") {
  ParameterSet params;
  const Linear layer(params, 3, 2);
  CHECK(Eigen::l1CacheSize() == kGemmL1Bytes);
  CHECK(Eigen::l2CacheSize() == kGemmL2Bytes);
  CHECK(Eigen::l3CacheSize() == kGemmL3Bytes);

  // Why: a gradient-sized product (a sum over 4096 samples) under another machine's caches is
  // split into other depth blocks and rounds differently.
  Rng rng(3, 3);
  const Eigen::MatrixXf a = random_matrix(64, 4096, rng), b = random_matrix(4096, 64, rng);
  const Eigen::MatrixXf pinned = a * b;
  Eigen::setCpuCacheSizes(32 * 1024, 256 * 1024, 8 * 1024 * 1024);
  const Eigen::MatrixXf elsewhere = a * b;
  Eigen::setCpuCacheSizes(kGemmL1Bytes, kGemmL2Bytes, kGemmL3Bytes);
  CHECK((pinned - elsewhere).cwiseAbs().maxCoeff() > 0.0f);
  CHECK((pinned - elsewhere).cwiseAbs().maxCoeff() < 1e-2f);
}
