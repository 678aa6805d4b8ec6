#include "rl/mlp.hpp"

#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cstdint>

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

namespace {
// Eigen's separate passes, as Mlp ran them before the one-pass loops: each layer's forward with
// its bias, then the ELU over the whole layer; backward, the ELU's derivative as its own pass.
struct SeparatePasses {
  std::vector<Eigen::MatrixXf> act;
  Eigen::MatrixXf out, dx;
  Eigen::VectorXf grad;

  SeparatePasses(const Mlp& mlp, const float* params, Eigen::Index num_params,
                 const Eigen::MatrixXf& x, const Eigen::MatrixXf& dout, bool vectorized) {
    const auto& layers = mlp.layers();
    const size_t n = layers.size();
    act.resize(n + 1);
    act[0] = x;
    for (size_t l = 0; l < n; ++l) {
      layers[l].forward(params, act[l], act[l + 1]);
      if (l + 1 == n) break;
      Eigen::MatrixXf& a = act[l + 1];
      if (vectorized)
        a = a.array().max(0.0f) + (a.array().min(0.0f).exp() - 1.0f);
      else
        a = a.unaryExpr([](float v) { return elu(v); });
    }
    out = act[n];
    grad = Eigen::VectorXf::Zero(num_params);
    Eigen::MatrixXf delta = dout, delta_next;
    for (size_t l = n; l-- > 0;) {
      layers[l].backward(params, act[l], delta, grad.data(), &delta_next);
      if (l == 0) break;
      if (vectorized)
        delta = delta_next.array() * (act[l].array().min(0.0f) + 1.0f);
      else
        delta = delta_next.array() *
                act[l].array().unaryExpr([](float y) { return y > 0.0f ? 1.0f : y + 1.0f; });
    }
    dx = delta_next;
  }
};

bool same_bits(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::equal(a.data(), a.data() + a.size(), b.data(), [](float u, float v) {
           return std::bit_cast<uint32_t>(u) == std::bit_cast<uint32_t>(v);
         });
}
}  // namespace

TEST_CASE("the MLP's one-pass bias, ELU and ELU derivative give the bits of separate passes",
          "[rl][mlp][elu]") {
  // 200 x 64 and 100 x 64 are whole packets (the one-pass loops, packets across column ends);
  // 7 x 5 and 9 x 5 are not (the separate passes); the scalar ELU runs one pass either way.
  const bool vectorized = GENERATE(true, false);
  const Eigen::Index cols = GENERATE(64, 5);
  const std::vector<int> hidden = cols == 64 ? std::vector<int>{200, 100} : std::vector<int>{7, 9};
  CAPTURE(vectorized, cols);
  ParameterSet params;
  Mlp mlp(params, 41, hidden, 12, vectorized);
  Rng rng(3, 1);
  mlp.init(params.data(), rng);
  const Eigen::MatrixXf x = 12.0f * random_matrix(41, cols, rng);  // deep into exp's tails
  const Eigen::MatrixXf dout = random_matrix(12, cols, rng);
  const SeparatePasses ref(mlp, params.data(), params.size(), x, dout, vectorized);

  Mlp::Workspace ws;
  const Eigen::MatrixXf y = mlp.forward(params.data(), x, ws);
  Eigen::VectorXf grad = Eigen::VectorXf::Zero(params.size());
  Eigen::MatrixXf dx;
  mlp.backward(params.data(), ws, dout, grad.data(), &dx);
  CHECK(same_bits(y, ref.out));
  for (size_t l = 1; l < ref.act.size(); ++l) CHECK(same_bits(ws.act[l], ref.act[l]));
  CHECK(same_bits(grad, ref.grad));
  CHECK(same_bits(dx, ref.dx));
  // Again through the same workspace (its buffers were swapped and reused).
  const Eigen::MatrixXf y2 = mlp.forward(params.data(), x, ws);
  Eigen::VectorXf grad2 = Eigen::VectorXf::Zero(params.size());
  mlp.backward(params.data(), ws, dout, grad2.data(), &dx);
  CHECK(same_bits(y2, ref.out));
  CHECK(same_bits(grad2, ref.grad));
  CHECK(same_bits(dx, ref.dx));
}
