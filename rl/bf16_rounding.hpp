#pragma once
// f32 -> bfloat16 rounding for the bf16 products (learner.precision = "bf16", rl/onednn_gemm.hpp):
// round to nearest even, as oneDNN's own conversion, NaN stays a (quiet) NaN, denormals are kept.
// Branch-free, so the compiler vectorises the loops that call it.
#include <bit>
#include <cstdint>
#include <vector>

#include "rl/learner_products.hpp"  // GemmOperand

namespace ogmp::rl {

inline uint16_t to_bf16(float x) {
  const uint32_t u = std::bit_cast<uint32_t>(x);
  const uint32_t rounded = (u + 0x7fffu + ((u >> 16) & 1u)) >> 16;
  const uint32_t quiet_nan = (u >> 16) | 0x40u;
  return static_cast<uint16_t>((u & 0x7fffffffu) > 0x7f800000u ? quiet_nan : rounded);
}

// The stored (rows x cols) matrix `m` as dense bf16 (column stride = rows) into `out`, which
// only grows: a buffer reused for operands of several sizes is never zero-filled again.
void round_to_bf16(const GemmOperand& m, std::vector<uint16_t>& out);
// The same into `out`, which has room for rows x cols values.
void round_to_bf16(const GemmOperand& m, uint16_t* out);

}  // namespace ogmp::rl
