#pragma once
// Helpers shared by the recurrent layers: where a sequence's state enters a step, and the
// columns a reset cuts.
#include <Eigen/Core>
#include <cstdint>

namespace ogmp::rl::detail {

// dst (R x B) = the state entering step t: `first` (R x B, or no columns = zero) at t = 0,
// `previous` (the last step's R x B output) otherwise; columns reset at step t are zero.
template <typename Dst, typename Prev>
void enter_step(Dst&& dst, int t, const Eigen::Ref<const Eigen::MatrixXf>& first,
                const Prev& previous, const uint8_t* reset) {
  const Eigen::Index batch = dst.cols();
  if (t > 0)
    dst = previous;
  else if (first.cols() == 0)
    dst.setZero();
  else
    dst = first;
  if (reset == nullptr) return;
  const uint8_t* r = reset + static_cast<Eigen::Index>(t) * batch;
  for (Eigen::Index b = 0; b < batch; ++b) {
    if (r[b]) dst.col(b).setZero();
  }
}

// A reset replaced the state with zero, so no gradient flows back across it.
template <typename M>
void cut_at_resets(M&& m, int t, const uint8_t* reset) {
  if (reset == nullptr) return;
  const Eigen::Index batch = m.cols();
  const uint8_t* r = reset + static_cast<Eigen::Index>(t) * batch;
  for (Eigen::Index b = 0; b < batch; ++b) {
    if (r[b]) m.col(b).setZero();
  }
}

}  // namespace ogmp::rl::detail
