#pragma once
// How the learner's large matrix products are computed (`[learner]` in a task config):
//   gemm = "eigen"   Eigen's GEMM, the arithmetic every committed result was produced with;
//   gemm = "onednn"  oneDNN's matmul primitives (rl/onednn_gemm.hpp), where ogmp was built with
//                    oneDNN (Debian's libdnnl-dev);
//   precision = "fp32" | "bf16"  operands of those products; bf16 rounds both operands to
//                    bfloat16 and accumulates in f32 (oneDNN only). Master weights, gradients,
//                    Adam, the normaliser and the losses stay f32 either way.
// The same setting serves rollout inference and the update, so both see the same policy.
//
// The layers (rl/linear.cpp, rl/lstm.cpp, rl/gru.cpp) compute every product through the functions
// below, one per kind of product, which pick the backend; each function's Eigen branch is the
// plain Eigen expression in its comment, so Eigen's arithmetic is that expression's.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "rl/prepacked_gemm.hpp"

namespace ogmp::rl {

enum class GemmBackend { kEigen, kOnednn };
enum class Precision { kFp32, kBf16 };

struct LearnerProducts {
  GemmBackend backend = GemmBackend::kEigen;
  Precision precision = Precision::kFp32;
  bool onednn() const { return backend == GemmBackend::kOnednn; }
  bool operator==(const LearnerProducts&) const = default;
};

GemmBackend gemm_backend_from_name(const std::string& name);  // "eigen" | "onednn"
Precision precision_from_name(const std::string& name);       // "fp32" | "bf16"
std::string gemm_backend_name(GemmBackend b);
std::string precision_name(Precision p);

// Checks a requested setting against this build and CPU and returns the one to run:
// oneDNN without it in the build, or bf16 with Eigen, is refused (ogmp::Error naming the keys);
// bf16 on a CPU whose oneDNN instruction set has no bf16 dot products (AVX512-BF16 or AMX) is
// not emulated: it warns once on stderr and runs f32 through oneDNN.
LearnerProducts resolve_learner_products(const LearnerProducts& requested);

// A stored column-major matrix (rows x cols, columns `stride` floats apart); op(M) = M^T when
// `transposed`. What oneDNN's products take (rl/onednn_gemm.hpp). `bf16`, where set, is the same
// matrix already rounded to bfloat16 (rl/bf16_rounding.hpp), dense (column stride = rows): a bf16
// product reads it instead of rounding `data` again (a weight used at every step of a sequence).
struct GemmOperand {
  const float* data = nullptr;
  Eigen::Index rows = 0, cols = 0, stride = 0;
  bool transposed = false;
  const uint16_t* bf16 = nullptr;
  Eigen::Index op_rows() const { return transposed ? cols : rows; }
  Eigen::Index op_cols() const { return transposed ? rows : cols; }
};

template <typename M>
GemmOperand gemm_operand(const M& m, bool transposed = false) {
  static_assert(M::InnerStrideAtCompileTime == 1, "products need unit inner stride");
  return {m.data(), m.rows(), m.cols(), m.outerStride(), transposed};
}

namespace detail {
// rl/onednn_gemm.hpp's onednn_gemm, reached from here without including the backend.
void onednn_product(Precision precision, const GemmOperand& a, const GemmOperand& b, float* c,
                    Eigen::Index ldc, bool accumulate);
// rl/bf16_rounding.hpp's round_to_bf16.
void round_to_bf16(const GemmOperand& m, std::vector<uint16_t>& out);

template <typename A, typename B, typename C>
void onednn_product(Precision precision, const A& a, bool ta, const B& b, bool tb, C& c,
                    bool accumulate) {
  onednn_product(precision, gemm_operand(a, ta), gemm_operand(b, tb), c.data(), c.outerStride(),
                 accumulate);
}
}  // namespace detail

// c += a b (c sized by the caller; also every product below): a layer's forward projection onto
// its bias.
template <typename A, typename B, typename C>
void add_product(const LearnerProducts& p, const A& a, const B& b, C&& c) {
  if (p.onednn())
    detail::onednn_product(p.precision, a, false, b, false, c, true);
  else
    c.noalias() += a * b;
}

// c += a b^T: weight gradients (output gradients times inputs).
template <typename A, typename B, typename C>
void add_product_abt(const LearnerProducts& p, const A& a, const B& b, C&& c) {
  if (p.onednn())
    detail::onednn_product(p.precision, a, false, b, true, c, true);
  else
    c.noalias() += a * b.transpose();
}

// c = a b: a forward product without a bias to accumulate onto.
template <typename A, typename B, typename C>
void set_product(const LearnerProducts& p, const A& a, const B& b, C&& c) {
  if (p.onednn())
    detail::onednn_product(p.precision, a, false, b, false, c, false);
  else
    c.noalias() = a * b;
}

// c = a^T b: input gradients (weights transposed times output gradients).
template <typename A, typename B, typename C>
void set_product_atb(const LearnerProducts& p, const A& a, const B& b, C&& c) {
  if (p.onednn())
    detail::onednn_product(p.precision, a, true, b, false, c, false);
  else
    c.noalias() = a.transpose() * b;
}

// op(W) b for one W and a new right-hand side of the same width at every step of a sequence
// (an LSTM's recurrent product): Eigen packs op(W) once per sequence (rl/prepacked_gemm.hpp,
// bitwise `c.noalias() += op(W) * b`), oneDNN reuses its primitive. `w`'s storage must stay
// alive and unchanged while the products run. In bf16, W is rounded once per sequence, not at
// every step (the same bits either way: rounding is deterministic).
class StepProduct {
 public:
  void prepare(const LearnerProducts& p, const Eigen::Map<const Eigen::MatrixXf>& w,
               bool transposed, Eigen::Index cols) {
    products_ = p;
    w_ = gemm_operand(w, transposed);
    w16_.clear();
    if (p.onednn() && p.precision == Precision::kBf16) detail::round_to_bf16(w_, w16_);
    if (!p.onednn()) packed_.pack(w, transposed, cols);
  }
  // c += op(W) b
  template <typename B, typename C>
  void add(const B& b, C&& c) const {
    if (products_.onednn())
      detail::onednn_product(products_.precision, weight(), gemm_operand(b), c.data(),
                             c.outerStride(), true);
    else
      packed_.add_product(b, c);
  }
  // c = op(W) b
  template <typename B, typename C>
  void set(const B& b, C&& c) const {
    if (products_.onednn())
      detail::onednn_product(products_.precision, weight(), gemm_operand(b), c.data(),
                             c.outerStride(), false);
    else
      packed_.set_product(b, c);
  }

 private:
  // The rounded copy is looked up at each call, so a copied StepProduct reads its own.
  GemmOperand weight() const {
    GemmOperand w = w_;
    w.bf16 = w16_.empty() ? nullptr : w16_.data();
    return w;
  }

  LearnerProducts products_;
  GemmOperand w_;
  std::vector<uint16_t> w16_;
  PrepackedGemm packed_;
};

}  // namespace ogmp::rl
