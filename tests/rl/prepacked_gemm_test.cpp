// The prepacked recurrent product gives bitwise Eigen's results for every shape it meets:
// one block, several depth and row blocks, a transposed weight, strided outputs, and the
// shapes it forwards to Eigen (tiny products, a single column or row).
#include "rl/prepacked_gemm.hpp"

#include <catch2/catch.hpp>
#include <cstring>

#include "common/rng.hpp"
#include "rl/gemm_blocking.hpp"

using namespace ogmp;
using rl::PrepackedGemm;

namespace {

Eigen::MatrixXf random(Eigen::Index r, Eigen::Index c, Rng& rng) {
  Eigen::MatrixXf m(r, c);
  for (Eigen::Index i = 0; i < m.size(); ++i)
    m.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
  return m;
}

bool bitwise_equal(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<size_t>(a.size())) == 0;
}

// op(W) * B accumulated twice onto C (as two recurrent steps reuse one pack), ours and Eigen's.
void check_shape(Eigen::Index rows, Eigen::Index depth, Eigen::Index cols, bool transposed,
                 bool expect_blocked) {
  INFO("op(W) " << rows << " x " << depth << ", B " << depth << " x " << cols
                << (transposed ? ", W transposed" : ""));
  Rng rng(static_cast<uint64_t>(rows * 131 + depth * 7 + cols), 3);
  const Eigen::MatrixXf w_store = transposed ? random(depth, rows, rng) : random(rows, depth, rng);
  const PrepackedGemm::ConstMap w(w_store.data(), w_store.rows(), w_store.cols());
  const Eigen::MatrixXf b1 = random(depth, cols, rng), b2 = random(depth, cols, rng);
  // C is a block of a taller matrix: outer stride larger than its rows.
  Eigen::MatrixXf ours = random(rows + 5, cols, rng);
  Eigen::MatrixXf eigen = ours;
  PrepackedGemm p;
  p.pack(w, transposed, cols);
  CHECK(p.blocked() == expect_blocked);
  p.add_product(b1, ours.middleRows(2, rows));
  p.add_product(b2, ours.middleRows(2, rows));
  if (transposed) {
    eigen.middleRows(2, rows).noalias() += w.transpose() * b1;
    eigen.middleRows(2, rows).noalias() += w.transpose() * b2;
  } else {
    eigen.middleRows(2, rows).noalias() += w * b1;
    eigen.middleRows(2, rows).noalias() += w * b2;
  }
  CHECK(bitwise_equal(ours, eigen));
  // And the assigning form.
  Eigen::MatrixXf set_ours(rows, cols), set_eigen(rows, cols);
  p.set_product(b1, set_ours);
  if (transposed)
    set_eigen.noalias() = w.transpose() * b1;
  else
    set_eigen.noalias() = w * b1;
  CHECK(bitwise_equal(set_ours, set_eigen));
}

}  // namespace

TEST_CASE("prepacked products are bitwise Eigen's", "[rl][gemm]") {
  rl::pin_gemm_blocking();
  check_shape(512, 128, 64, false, true);   // the LSTM-128 step over a 64-env chunk
  check_shape(128, 512, 64, true, true);    // its backward, W_hh transposed
  check_shape(384, 128, 100, false, true);  // GRU-128, an odd chunk
  check_shape(600, 700, 70, false, true);   // several depth blocks
  check_shape(4000, 300, 40, true, true);   // several row blocks
  check_shape(3, 5, 4, false, false);       // tiny: Eigen's coefficient-based product
  check_shape(64, 32, 1, false, false);     // one column: GEMV
  check_shape(1, 32, 16, true, false);      // one row
}

TEST_CASE("a prepacked product names a shape it was not packed for", "[rl][gemm][bad_input]") {
  const Eigen::MatrixXf w = Eigen::MatrixXf::Ones(8, 4);
  PrepackedGemm p;
  p.pack(PrepackedGemm::ConstMap(w.data(), 8, 4), false, 6);
  Eigen::MatrixXf c(8, 6);
  const Eigen::MatrixXf wrong = Eigen::MatrixXf::Ones(4, 5);
  CHECK_THROWS_WITH(p.add_product(wrong, c),
                    Catch::Matchers::Contains("packed for (8 x 4) * (4 x 6)"));
}
