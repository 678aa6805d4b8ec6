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
void round_to_bf16(const GemmOperand& m, uint16_t* out);

template <typename A, typename B, typename C>
void onednn_product(Precision precision, const A& a, bool ta, const B& b, bool tb, C& c,
                    bool accumulate, const uint16_t* a16, const uint16_t* b16) {
  GemmOperand oa = gemm_operand(a, ta), ob = gemm_operand(b, tb);
  oa.bf16 = a16;
  ob.bf16 = b16;
  onednn_product(precision, oa, ob, c.data(), c.outerStride(), accumulate);
}
}  // namespace detail

inline bool bf16_products(const LearnerProducts& p) {
  return p.onednn() && p.precision == Precision::kBf16;
}

// The products below take, where the caller has one, an operand's bf16 copy (a16, b16: the
// stored matrix rounded, dense, as Bf16Copy makes it), which a bf16 product reads instead of
// rounding the operand again; every other path ignores them.

// c += a b (c sized by the caller; also every product below): a layer's forward projection onto
// its bias.
template <typename A, typename B, typename C>
void add_product(const LearnerProducts& p, const A& a, const B& b, C&& c,
                 const uint16_t* a16 = nullptr, const uint16_t* b16 = nullptr) {
  if (p.onednn())
    detail::onednn_product(p.precision, a, false, b, false, c, true, a16, b16);
  else
    c.noalias() += a * b;
}

// c += a b^T: weight gradients (output gradients times inputs).
template <typename A, typename B, typename C>
void add_product_abt(const LearnerProducts& p, const A& a, const B& b, C&& c,
                     const uint16_t* a16 = nullptr, const uint16_t* b16 = nullptr) {
  if (p.onednn())
    detail::onednn_product(p.precision, a, false, b, true, c, true, a16, b16);
  else
    c.noalias() += a * b.transpose();
}

// c = a b: a forward product without a bias to accumulate onto.
template <typename A, typename B, typename C>
void set_product(const LearnerProducts& p, const A& a, const B& b, C&& c,
                 const uint16_t* a16 = nullptr, const uint16_t* b16 = nullptr) {
  if (p.onednn())
    detail::onednn_product(p.precision, a, false, b, false, c, false, a16, b16);
  else
    c.noalias() = a * b;
}

// c = a^T b: input gradients (weights transposed times output gradients).
template <typename A, typename B, typename C>
void set_product_atb(const LearnerProducts& p, const A& a, const B& b, C&& c,
                     const uint16_t* a16 = nullptr, const uint16_t* b16 = nullptr) {
  if (p.onednn())
    detail::onednn_product(p.precision, a, true, b, false, c, false, a16, b16);
  else
    c.noalias() = a.transpose() * b;
}

// One operand's bf16 copy, rounded once where it feeds several bf16 products (a layer's input
// read by its forward product and again by its weight gradient; an output gradient read by the
// weight gradient and the input gradient). Rounding is deterministic, so a product that reads
// the copy computes the bits it would compute rounding the operand itself. Outside bf16 it
// holds nothing and data() is null. The copy is of the values at the time of round() (or of
// what the caller wrote through columns()): it must be remade when they change.
class Bf16Copy {
 public:
  // Rounds the stored matrix m (any outer stride) when p is bf16; otherwise clears the copy.
  template <typename M>
  const uint16_t* round(const LearnerProducts& p, const M& m) {
    if (!bf16_products(p)) return clear();
    detail::round_to_bf16(gemm_operand(m), buf_);
    active_ = true;
    return buf_.data();
  }
  // For a copy written in pieces (one step's columns at a time): room for rows x cols, dense.
  uint16_t* reserve(const LearnerProducts& p, Eigen::Index rows, Eigen::Index cols) {
    if (!bf16_products(p)) return clear();
    const auto n = static_cast<size_t>(rows * cols);
    if (buf_.size() < n) buf_.resize(n);
    active_ = true;
    return buf_.data();
  }
  // The copy of the matrix's columns from `col` on (rows = the stored matrix's), or null.
  const uint16_t* data(Eigen::Index rows = 0, Eigen::Index col = 0) const {
    return active_ ? buf_.data() + rows * col : nullptr;
  }
  uint16_t* data(Eigen::Index rows = 0, Eigen::Index col = 0) {
    return active_ ? buf_.data() + rows * col : nullptr;
  }

 private:
  uint16_t* clear() {
    active_ = false;
    return nullptr;
  }
  std::vector<uint16_t> buf_;  // only grows: never zero-filled again
  bool active_ = false;
};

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
    if (bf16_products(p)) detail::round_to_bf16(w_, w16_);
    if (!p.onednn()) packed_.pack(w, transposed, cols);
  }
  // c += op(W) b; b16: b's bf16 copy where the caller has one (as for the products above).
  template <typename B, typename C>
  void add(const B& b, C&& c, const uint16_t* b16 = nullptr) const {
    if (products_.onednn())
      detail::onednn_product(products_.precision, weight(), rhs(b, b16), c.data(), c.outerStride(),
                             true);
    else
      packed_.add_product(b, c);
  }
  // c = op(W) b
  template <typename B, typename C>
  void set(const B& b, C&& c, const uint16_t* b16 = nullptr) const {
    if (products_.onednn())
      detail::onednn_product(products_.precision, weight(), rhs(b, b16), c.data(), c.outerStride(),
                             false);
    else
      packed_.set_product(b, c);
  }

 private:
  template <typename B>
  static GemmOperand rhs(const B& b, const uint16_t* b16) {
    GemmOperand o = gemm_operand(b);
    o.bf16 = b16;
    return o;
  }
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
