#pragma once
// Eigen picks its GEMM blocking from the cache sizes it reads from the CPU at run time. The
// depth block (kc) decides how each long sum is split, so two machines with different caches
// round differently: a committed checkpoint would train and evaluate to other numbers
// elsewhere. Pinning the sizes makes the arithmetic depend on the build's instruction set only.
#include <cstddef>

namespace ogmp::rl {

// The sizes Eigen is given: those of the machines ogmp's figures come from (48 KiB L1 data,
// 1 MiB L2 per core, a 32 MiB L3 slice). On a machine with smaller caches the blocks are a
// little large for its L1; the arithmetic stays the same.
inline constexpr std::ptrdiff_t kGemmL1Bytes = 48 * 1024;
inline constexpr std::ptrdiff_t kGemmL2Bytes = 1024 * 1024;
inline constexpr std::ptrdiff_t kGemmL3Bytes = 32 * 1024 * 1024;

// Sets them once per process; every network layer calls it before its first product.
void pin_gemm_blocking();

}  // namespace ogmp::rl
