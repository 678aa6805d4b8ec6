#pragma once
// The rho-bound termination of the paper (eq. 2): an episode leaves the oracle's guidance when
// the state strays too far from the current reference on some axis. One function for every
// task, with one meaning of a zero bound: rho[a] = 0 leaves axis a unchecked (a task that
// bounds only some axes, e.g. the base's x and y but not its height, says so with a zero).
#include <Eigen/Core>
#include <cmath>

namespace ogmp::oracle {

// The first checked axis a (rho[a] > 0) with |x[a] - x_ref[a]| > rho[a], or -1 when every
// checked axis is inside its bound; a deviation equal to the bound is inside it. x, x_ref and
// rho are vectors of the same length (one per axis). The axis tells why an episode ended.
template <typename X, typename Ref, typename Rho>
int first_rho_violation(const Eigen::MatrixBase<X>& x, const Eigen::MatrixBase<Ref>& x_ref,
                        const Eigen::MatrixBase<Rho>& rho) {
  eigen_assert(x.size() == rho.size() && x_ref.size() == rho.size());
  for (Eigen::Index a = 0; a < rho.size(); ++a) {
    if (rho[a] > 0 && std::abs(x[a] - x_ref[a]) > rho[a]) return static_cast<int>(a);
  }
  return -1;
}

// True when some checked axis is outside its bound (first_rho_violation's axis exists).
template <typename X, typename Ref, typename Rho>
bool rho_violated(const Eigen::MatrixBase<X>& x, const Eigen::MatrixBase<Ref>& x_ref,
                  const Eigen::MatrixBase<Rho>& rho) {
  return first_rho_violation(x, x_ref, rho) >= 0;
}

}  // namespace ogmp::oracle
