// onednn_gemm.hpp for a build without oneDNN (libdnnl-dev not found): learner.gemm = "onednn"
// is refused by resolve_learner_products before any product runs.
#include "common/error.hpp"
#include "rl/onednn_gemm.hpp"

namespace ogmp::rl {

bool onednn_built() {
  return false;
}

void onednn_gemm(Precision, const GemmOperand&, const GemmOperand&, float*, Eigen::Index, bool) {
  throw Error("this ogmp was built without oneDNN (install libdnnl-dev and rebuild)");
}

std::string onednn_version() {
  return "none";
}
std::string onednn_isa_name() {
  return "none";
}
bool onednn_native_bf16() {
  return false;
}
std::string onednn_impl_info(Precision, Eigen::Index, Eigen::Index, Eigen::Index) {
  return "none";
}

}  // namespace ogmp::rl
