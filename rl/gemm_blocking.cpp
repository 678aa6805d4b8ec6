#include "rl/gemm_blocking.hpp"

#include <Eigen/Core>

namespace ogmp::rl {

void pin_gemm_blocking() {
  static const bool pinned = [] {
    Eigen::setCpuCacheSizes(kGemmL1Bytes, kGemmL2Bytes, kGemmL3Bytes);
    return true;
  }();
  (void)pinned;
}

}  // namespace ogmp::rl
