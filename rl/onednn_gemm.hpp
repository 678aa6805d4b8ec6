#pragma once
// The learner's products through oneDNN's matmul primitive (learner.gemm = "onednn").
//
// C (m x n, column-major) = op(A) op(B), or C += op(A) op(B), for column-major A and B with any
// outer stride. A primitive is created once per shape, precision and layout, per thread, and
// reused. Each call runs on the calling thread only (one OpenMP thread: Debian's oneDNN uses
// OpenMP), so a TBB chunk's products stay on the worker that owns the chunk, and a product's
// result depends on its shape, precision and the instruction set oneDNN picked, never on the
// thread count.
//
// bf16: both operands are rounded to bfloat16 (round to nearest even, rl/bf16_rounding.hpp) into
// per-thread buffers, except one that carries its rounded copy (GemmOperand::bf16); products
// accumulate in f32 and C stays f32.
//
// Without oneDNN in the build, onednn_built() is false and onednn_gemm throws.
#include <Eigen/Core>
#include <string>

#include "rl/learner_products.hpp"  // Precision, GemmOperand

namespace ogmp::rl {

bool onednn_built();

// c (op_rows(a) x op_cols(b), column stride ldc) = op(a) op(b), or += when `accumulate`.
void onednn_gemm(Precision precision, const GemmOperand& a, const GemmOperand& b, float* c,
                 Eigen::Index ldc, bool accumulate);

// The same into an Eigen matrix or block with unit inner stride (sized by the caller).
template <typename C>
void onednn_gemm(Precision precision, const GemmOperand& a, const GemmOperand& b, C&& c,
                 bool accumulate) {
  onednn_gemm(precision, a, b, c.data(), c.outerStride(), accumulate);
}

// What oneDNN runs on this machine: its version, the instruction set it dispatches to
// (dnnl::get_effective_cpu_isa; ONEDNN_MAX_CPU_ISA caps it), whether that set has bf16 dot
// products, and the implementation it picks for an (m x k) * (k x n) product.
std::string onednn_version();
std::string onednn_isa_name();
bool onednn_native_bf16();
std::string onednn_impl_info(Precision precision, Eigen::Index m, Eigen::Index k, Eigen::Index n);

}  // namespace ogmp::rl
