#pragma once
// How the learner's large matrix products are computed (`[learner]` in a task config):
//   gemm = "eigen"   Eigen's GEMM, the arithmetic every committed result was produced with;
//   gemm = "onednn"  oneDNN's matmul primitives (rl/onednn_gemm.hpp), where ogmp was built with
//                    oneDNN (Debian's libdnnl-dev);
//   precision = "fp32" | "bf16"  operands of those products; bf16 rounds both operands to
//                    bfloat16 and accumulates in f32 (oneDNN only). Master weights, gradients,
//                    Adam, the normaliser and the losses stay f32 either way.
// The same setting serves rollout inference and the update, so both see the same policy.
#include <string>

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

}  // namespace ogmp::rl
