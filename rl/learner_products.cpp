#include "rl/learner_products.hpp"

#include <cstdio>
#include <mutex>

#include "common/error.hpp"
#include "rl/bf16_rounding.hpp"
#include "rl/onednn_gemm.hpp"

namespace ogmp::rl {

GemmBackend gemm_backend_from_name(const std::string& name) {
  if (name == "eigen") return GemmBackend::kEigen;
  if (name == "onednn") return GemmBackend::kOnednn;
  throw Error("unknown learner.gemm '" + name + "' (expected \"eigen\" or \"onednn\")");
}

Precision precision_from_name(const std::string& name) {
  if (name == "fp32") return Precision::kFp32;
  if (name == "bf16") return Precision::kBf16;
  throw Error("unknown learner.precision '" + name + "' (expected \"fp32\" or \"bf16\")");
}

std::string gemm_backend_name(GemmBackend b) {
  return b == GemmBackend::kOnednn ? "onednn" : "eigen";
}

std::string precision_name(Precision p) {
  return p == Precision::kBf16 ? "bf16" : "fp32";
}

namespace detail {
void onednn_product(Precision precision, const GemmOperand& a, const GemmOperand& b, float* c,
                    Eigen::Index ldc, bool accumulate) {
  onednn_gemm(precision, a, b, c, ldc, accumulate);
}
void round_to_bf16(const GemmOperand& m, std::vector<uint16_t>& out) {
  rl::round_to_bf16(m, out);
}
void round_to_bf16(const GemmOperand& m, uint16_t* out) {
  rl::round_to_bf16(m, out);
}
}  // namespace detail

LearnerProducts resolve_learner_products(const LearnerProducts& requested) {
  if (requested.onednn() && !onednn_built()) {
    throw Error(
        "learner.gemm = \"onednn\": this ogmp was built without oneDNN (install libdnnl-dev "
        "and rebuild, or set learner.gemm = \"eigen\")");
  }
  if (requested.precision == Precision::kBf16 && !requested.onednn()) {
    throw Error(
        "learner.precision = \"bf16\" needs learner.gemm = \"onednn\" (Eigen's products are "
        "f32 only)");
  }
  LearnerProducts run = requested;
  if (run.precision == Precision::kBf16 && !onednn_native_bf16()) {
    // Emulated bf16 would be slower than f32 and still round: run f32 and say so, once.
    static std::once_flag warned;
    std::call_once(warned, [] {
      std::fprintf(stderr,
                   "ogmp: learner.precision = \"bf16\": oneDNN's instruction set on this CPU (%s) "
                   "has no bf16 dot products (AVX512-BF16 or AMX); the learner runs fp32\n",
                   onednn_isa_name().c_str());
    });
    run.precision = Precision::kFp32;
  }
  return run;
}

}  // namespace ogmp::rl
