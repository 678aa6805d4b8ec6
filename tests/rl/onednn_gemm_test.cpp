// The oneDNN products (learner.gemm = "onednn") against a plain reference product, and the
// layers' gradients on that path. Skipped, with a warning, in a build without oneDNN.
#include "rl/onednn_gemm.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "rl/gru.hpp"
#include "rl/learner_products.hpp"
#include "rl/lstm.hpp"
#include "rl/mlp.hpp"
#include "tests/rl/gradient_check.hpp"
#include "tests/rl/mlp_check.hpp"
#include "tests/rl/recurrent_check.hpp"

using namespace ogmp;
using namespace ogmp::rl;

namespace {

bool have_onednn() {
  if (onednn_built()) return true;
  WARN("built without oneDNN: nothing to test");
  return false;
}

float bf16_round(float x) {  // round to nearest even, the value a bf16 operand holds
  uint32_t u;
  std::memcpy(&u, &x, 4);
  u = (u + 0x7fffu + ((u >> 16) & 1u)) & 0xffff0000u;
  float r;
  std::memcpy(&r, &u, 4);
  return r;
}

struct Case {
  int m, k, n;
  bool ta, tb, accumulate;
};

// op(A) op(B) (+ C) in double from the stored matrices, and the sum of |terms| for a bound.
void reference(const Case& c, const Eigen::MatrixXf& a, const Eigen::MatrixXf& b,
               const Eigen::MatrixXf& c0, bool bf16, Eigen::MatrixXd& out, Eigen::MatrixXd& mag) {
  out.resize(c.m, c.n);
  mag.resize(c.m, c.n);
  const auto q = [bf16](float v) { return static_cast<double>(bf16 ? bf16_round(v) : v); };
  for (int i = 0; i < c.m; ++i) {
    for (int j = 0; j < c.n; ++j) {
      double s = c.accumulate ? c0(i, j) : 0.0, abs = c.accumulate ? std::abs(c0(i, j)) : 0.0;
      for (int p = 0; p < c.k; ++p) {
        const double t = q(c.ta ? a(p, i) : a(i, p)) * q(c.tb ? b(j, p) : b(p, j));
        s += t;
        abs += std::abs(t);
      }
      out(i, j) = s;
      mag(i, j) = abs;
    }
  }
}

// Runs one case on blocks of larger matrices (outer stride > rows), as the layers pass them.
void check_case(const Case& c, Precision precision) {
  INFO("(" << c.m << " x " << c.k << ") * (" << c.k << " x " << c.n << ")" << (c.ta ? " A^T" : "")
           << (c.tb ? " B^T" : "") << (c.accumulate ? " accumulate" : "") << " "
           << precision_name(precision));
  Rng rng(static_cast<uint64_t>(c.m * 131 + c.k * 17 + c.n), 3);
  const int ar = c.ta ? c.k : c.m, ac = c.ta ? c.m : c.k;
  const int br = c.tb ? c.n : c.k, bc = c.tb ? c.k : c.n;
  const Eigen::MatrixXf big_a = test::random_matrix(ar + 3, ac, rng);
  const Eigen::MatrixXf big_b = test::random_matrix(br + 2, bc, rng);
  Eigen::MatrixXf big_c = test::random_matrix(c.m + 5, c.n, rng);
  const Eigen::MatrixXf a = big_a.topRows(ar), b = big_b.topRows(br), c0 = big_c.topRows(c.m);
  auto block_c = big_c.topRows(c.m);
  onednn_gemm(precision, GemmOperand{big_a.data(), ar, ac, big_a.rows(), c.ta},
              GemmOperand{big_b.data(), br, bc, big_b.rows(), c.tb}, big_c.data(), big_c.rows(),
              c.accumulate);
  const bool bf16 = precision == Precision::kBf16;
  Eigen::MatrixXd want, mag;
  reference(c, a, b, c0, bf16, want, mag);
  // f32 sums in any order: each of the k terms (and C) can pick up one rounding of the running
  // sum, so k+1 units of 2^-24 of the sum of |terms| bound the error. bf16: the same bound
  // holds against the product of the bf16-rounded operands, since those products are exact.
  double worst = 0;
  for (int i = 0; i < c.m; ++i) {
    for (int j = 0; j < c.n; ++j) {
      const double bound = (c.k + 1) * std::ldexp(1.0, -24) * mag(i, j) + 1e-30;
      worst = std::max(worst, std::abs(block_c(i, j) - want(i, j)) / bound);
    }
  }
  CHECK(worst <= 1.0);
  // Rows of C outside the block are left alone.
  const Eigen::MatrixXf untouched = big_c.bottomRows(5);
  Rng again(static_cast<uint64_t>(c.m * 131 + c.k * 17 + c.n), 3);
  test::random_matrix(ar + 3, ac, again);
  test::random_matrix(br + 2, bc, again);
  CHECK(untouched == test::random_matrix(c.m + 5, c.n, again).bottomRows(5));
}

const Case kCases[] = {
    {1, 1, 1, false, false, false},      {1, 1, 1, true, true, true},
    {5, 1, 7, false, false, false},      {5, 1, 7, false, true, true},
    {17, 33, 19, false, false, false},   {17, 33, 19, true, false, true},
    {17, 33, 19, false, true, false},    {17, 33, 19, true, true, true},
    {1, 45, 3, false, false, true},      {23, 45, 1, true, false, false},
    {100, 200, 37, false, false, false}, {512, 41, 31, false, false, true},
};

}  // namespace

TEST_CASE("oneDNN products match a plain product on odd shapes, f32 and bf16", "[rl][onednn]") {
  if (!have_onednn()) return;
  for (const Case& c : kCases) {
    check_case(c, Precision::kFp32);
    check_case(c, Precision::kBf16);
  }
}

TEST_CASE("a oneDNN f32 product with one term is exact", "[rl][onednn]") {
  if (!have_onednn()) return;
  // K = 1 without accumulation: each entry is one product, rounded once, as the plain one.
  Rng rng(4, 4);
  const Eigen::MatrixXf a = test::random_matrix(9, 1, rng), b = test::random_matrix(1, 13, rng);
  Eigen::MatrixXf c(9, 13);
  onednn_gemm(Precision::kFp32, gemm_operand(a), gemm_operand(b), c, false);
  const Eigen::MatrixXf want = (a.col(0) * b.row(0)).eval();
  CHECK(std::memcmp(c.data(), want.data(), sizeof(float) * 9 * 13) == 0);
}

TEST_CASE("oneDNN products give the same bits on every call and on a copy of the operands",
          "[rl][onednn][determinism]") {
  if (!have_onednn()) return;
  Rng rng(8, 1);
  const Eigen::MatrixXf a = test::random_matrix(64, 77, rng), b = test::random_matrix(77, 50, rng);
  for (Precision p : {Precision::kFp32, Precision::kBf16}) {
    Eigen::MatrixXf c1(64, 50), c2(64, 50);
    onednn_gemm(p, gemm_operand(a), gemm_operand(b), c1, false);
    const Eigen::MatrixXf a2 = a, b2 = b;
    onednn_gemm(p, gemm_operand(a2), gemm_operand(b2), c2, false);
    CHECK(std::memcmp(c1.data(), c2.data(), sizeof(float) * 64 * 50) == 0);
  }
}

TEST_CASE("a oneDNN product refuses operands whose inner sizes differ", "[rl][onednn][bad_input]") {
  if (!have_onednn()) return;
  const Eigen::MatrixXf a = Eigen::MatrixXf::Ones(3, 4), b = Eigen::MatrixXf::Ones(5, 2);
  Eigen::MatrixXf c(3, 2);
  CHECK_THROWS_WITH(onednn_gemm(Precision::kFp32, gemm_operand(a), gemm_operand(b), c, false),
                    Catch::Contains("inner sizes differ"));
}

TEST_CASE("learner products: names, and what a build or CPU cannot run is refused or falls back",
          "[rl][onednn][onednn-fallback]") {
  CHECK(gemm_backend_from_name("onednn") == GemmBackend::kOnednn);
  CHECK(precision_from_name("bf16") == Precision::kBf16);
  CHECK_THROWS_WITH(precision_from_name("fp16"), Catch::Contains("learner.precision"));
  CHECK_THROWS_WITH(resolve_learner_products({GemmBackend::kEigen, Precision::kBf16}),
                    Catch::Contains("learner.gemm = \"onednn\""));
  CHECK(resolve_learner_products({}) == LearnerProducts{});
  if (!onednn_built()) {
    CHECK_THROWS_WITH(resolve_learner_products({GemmBackend::kOnednn, Precision::kFp32}),
                      Catch::Contains("without oneDNN"));
    return;
  }
  // bf16 runs where oneDNN's instruction set has bf16 dot products, f32 (with a warning) where
  // not; ctest also runs this case with ONEDNN_MAX_CPU_ISA=AVX512_CORE for the second branch.
  const LearnerProducts bf16{GemmBackend::kOnednn, Precision::kBf16};
  const LearnerProducts run = resolve_learner_products(bf16);
  INFO("oneDNN ISA " << onednn_isa_name());
  const char* cap = std::getenv("ONEDNN_MAX_CPU_ISA");
  if (cap != nullptr && std::string(cap) == "AVX512_CORE") CHECK_FALSE(onednn_native_bf16());
  CHECK(run.backend == GemmBackend::kOnednn);
  CHECK(run.precision == (onednn_native_bf16() ? Precision::kBf16 : Precision::kFp32));
}

TEST_CASE("MLP gradients on the oneDNN f32 path match finite differences", "[rl][onednn][mlp]") {
  if (!have_onednn()) return;
  test::check_mlp_gradients({GemmBackend::kOnednn, Precision::kFp32});
}

TEST_CASE("LSTM gradients on the oneDNN f32 path match finite differences", "[rl][onednn][lstm]") {
  if (!have_onednn()) return;
  test::check_recurrent_gradients<Lstm>(3, 4, {GemmBackend::kOnednn, Precision::kFp32});
}

TEST_CASE("GRU gradients on the oneDNN f32 path match finite differences", "[rl][onednn][gru]") {
  if (!have_onednn()) return;
  test::check_recurrent_gradients<Gru>(3, 4, {GemmBackend::kOnednn, Precision::kFp32});
}

TEST_CASE("layers on the oneDNN path agree with Eigen (f32 closely, bf16 within its rounding)",
          "[rl][onednn]") {
  if (!have_onednn()) return;
  ParameterSet params;
  Lstm lstm(params, 41, 32);
  Rng rng(6, 6);
  lstm.init(params.data(), rng);
  const Eigen::MatrixXf x = test::random_matrix(41, 8 * 19, rng);
  const Eigen::MatrixXf state = test::random_matrix(64, 19, rng, 0.5f);
  Lstm::Workspace ws;
  const Eigen::MatrixXf eigen = lstm.forward(params.data(), x, 19, state, nullptr, ws);
  for (Precision p : {Precision::kFp32, Precision::kBf16}) {
    lstm.set_products({GemmBackend::kOnednn, p});
    const Eigen::MatrixXf onednn = lstm.forward(params.data(), x, 19, state, nullptr, ws);
    // Outputs are in (-1, 1); f32 differs by reassociation only, bf16 by 8-bit operands
    // (relative 2^-9 each) over 73 terms of size ~0.2, through 8 steps.
    const float tolerance = p == Precision::kFp32 ? 1e-5f : 3e-2f;
    INFO(precision_name(p) << ": max |difference| " << (onednn - eigen).cwiseAbs().maxCoeff());
    CHECK((onednn - eigen).cwiseAbs().maxCoeff() < tolerance);
    // Where bf16 runs, it rounds: the products are not f32 ones.
    if (p == Precision::kBf16 && onednn_native_bf16())
      CHECK((onednn - eigen).cwiseAbs().maxCoeff() > 1e-4f);
  }
}

TEST_CASE("each learner product is the plain Eigen expression on Eigen, oneDNN's product on oneDNN",
          "[rl][onednn][products]") {
  // The layers name each product once (rl/learner_products.hpp); the dispatch must not change
  // the arithmetic of either backend.
  Rng rng(4, 9);
  const Eigen::MatrixXf a = test::random_matrix(37, 23, rng), b = test::random_matrix(23, 29, rng);
  const Eigen::MatrixXf bt = test::random_matrix(29, 23, rng),
                        at = test::random_matrix(23, 37, rng);
  const Eigen::MatrixXf c0 = test::random_matrix(37, 29, rng);
  auto same = [](const Eigen::MatrixXf& x, const Eigen::MatrixXf& y) {
    return x.rows() == y.rows() && x.cols() == y.cols() &&
           std::memcmp(x.data(), y.data(), sizeof(float) * x.size()) == 0;
  };
  std::vector<LearnerProducts> backends{{}};
  if (onednn_built()) backends.push_back({GemmBackend::kOnednn, Precision::kFp32});
  for (const LearnerProducts& p : backends) {
    INFO(gemm_backend_name(p.backend));
    Eigen::MatrixXf got = c0, want = c0;
    add_product(p, a, b, got);
    if (p.onednn())
      onednn_gemm(p.precision, gemm_operand(a), gemm_operand(b), want, true);
    else
      want.noalias() += a * b;
    CHECK(same(got, want));

    got = c0, want = c0;
    add_product_abt(p, a, bt, got);
    if (p.onednn())
      onednn_gemm(p.precision, gemm_operand(a), gemm_operand(bt, true), want, true);
    else
      want.noalias() += a * bt.transpose();
    CHECK(same(got, want));

    got.resize(37, 29);
    want.resize(37, 29);
    set_product(p, a, b, got);
    if (p.onednn())
      onednn_gemm(p.precision, gemm_operand(a), gemm_operand(b), want, false);
    else
      want.noalias() = a * b;
    CHECK(same(got, want));

    set_product_atb(p, at, b, got);
    if (p.onednn())
      onednn_gemm(p.precision, gemm_operand(at, true), gemm_operand(b), want, false);
    else
      want.noalias() = at.transpose() * b;
    CHECK(same(got, want));

    // The step product: W (37 x 23) prepared once, then += and = against the plain forms.
    const Eigen::Map<const Eigen::MatrixXf> w(a.data(), 37, 23);
    StepProduct step;
    step.prepare(p, w, false, 29);
    got = c0, want = c0;
    step.add(b, got);
    if (p.onednn())
      onednn_gemm(p.precision, gemm_operand(w), gemm_operand(b), want, true);
    else
      want.noalias() += w * b;
    CHECK(same(got, want));
    StepProduct step_t;
    step_t.prepare(p, w, true, 29);
    Eigen::MatrixXf got_t(23, 29), want_t(23, 29);
    const Eigen::MatrixXf rhs = test::random_matrix(37, 29, rng);
    step_t.set(rhs, got_t);
    if (p.onednn())
      onednn_gemm(p.precision, gemm_operand(w, true), gemm_operand(rhs), want_t, false);
    else
      want_t.noalias() = w.transpose() * rhs;
    CHECK(same(got_t, want_t));
  }
}

TEST_CASE("a bf16 product reading an operand's Bf16Copy gives the bits of rounding it itself",
          "[rl][onednn][bf16-copy]") {
  if (!have_onednn()) return;
  // The layers round an operand once and hand the copy to every product that reads it (whole,
  // transposed, or one step's columns of it): each such product must equal the one that
  // rounds the operand itself. Odd shapes, blocks with outer stride > rows.
  const LearnerProducts bf16{GemmBackend::kOnednn, Precision::kBf16};
  const auto same = [](const Eigen::MatrixXf& x, const Eigen::MatrixXf& y) {
    return std::memcmp(x.data(), y.data(), sizeof(float) * x.size()) == 0;
  };
  for (const Case& c : kCases) {
    INFO("(" << c.m << " x " << c.k << ") * (" << c.k << " x " << c.n << ")");
    Rng rng(static_cast<uint64_t>(c.m * 7 + c.k * 3 + c.n), 11);
    const Eigen::MatrixXf big_a = test::random_matrix(c.m + 3, c.k, rng);
    const Eigen::MatrixXf big_b = test::random_matrix(c.k + 2, c.n, rng);
    const Eigen::MatrixXf bt = test::random_matrix(c.n, c.k, rng);
    const Eigen::MatrixXf c0 = test::random_matrix(c.m, c.n, rng);
    const auto a = big_a.topRows(c.m);
    const auto b = big_b.topRows(c.k);
    Bf16Copy a16, b16, bt16;
    a16.round(bf16, a);
    b16.round(bf16, b);
    bt16.round(bf16, bt);
    Eigen::MatrixXf got = c0, want = c0;
    add_product(bf16, a, b, got, a16.data(), b16.data());
    add_product(bf16, a, b, want);
    CHECK(same(got, want));
    got = c0, want = c0;
    add_product_abt(bf16, a, bt, got, a16.data(), bt16.data());
    add_product_abt(bf16, a, bt, want);
    CHECK(same(got, want));
    got = c0, want = c0;
    set_product(bf16, a, b, got, nullptr, b16.data());  // one operand's copy only
    set_product(bf16, a, b, want);
    CHECK(same(got, want));
    // a^T b with a (k x m): take b's block as the transposed operand's partner.
    const Eigen::MatrixXf at = test::random_matrix(c.k, c.m, rng);
    Bf16Copy at16;
    at16.round(bf16, at);
    Eigen::MatrixXf got_t(c.m, c.n), want_t(c.m, c.n);
    set_product_atb(bf16, at, b, got_t, at16.data(), b16.data());
    set_product_atb(bf16, at, b, want_t);
    CHECK(same(got_t, want_t));
  }

  // A copy written one step's columns at a time (reserve + data(rows, col)) is the whole
  // matrix's copy, and a step product reading its columns equals one that rounds them.
  Rng rng(12, 12);
  const int rows = 37, batch = 5, steps = 7;
  const Eigen::MatrixXf m = test::random_matrix(rows, batch * steps, rng);
  Bf16Copy whole, pieces;
  whole.round(bf16, m);
  pieces.reserve(bf16, rows, batch * steps);
  for (int t = 0; t < steps; ++t)
    detail::round_to_bf16(gemm_operand(m.middleCols(t * batch, batch)),
                          pieces.data(rows, t * batch));
  CHECK(std::memcmp(whole.data(), pieces.data(), sizeof(uint16_t) * rows * batch * steps) == 0);
  const Eigen::MatrixXf w = test::random_matrix(rows, 19, rng);
  const Eigen::Map<const Eigen::MatrixXf> wmap(w.data(), rows, 19);
  StepProduct step;
  step.prepare(bf16, wmap, true, batch);
  for (int t = 0; t < steps; ++t) {
    const auto cols = m.middleCols(t * batch, batch);
    Eigen::MatrixXf got(19, batch), want(19, batch);
    step.set(cols, got, pieces.data(rows, t * batch));
    step.set(cols, want);
    CHECK(same(got, want));
  }

  // Outside bf16 a copy holds nothing, and the products ignore it.
  Bf16Copy none;
  CHECK(none.round(LearnerProducts{GemmBackend::kOnednn, Precision::kFp32}, m) == nullptr);
  CHECK(none.data() == nullptr);
  CHECK(none.reserve(LearnerProducts{}, rows, 3) == nullptr);
}
