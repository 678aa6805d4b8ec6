#pragma once
// The phase observation every task shares: sin and cos of 2 pi phase / H, so that the policy
// knows where along the oracle's reference window it is (the phase runs 0..H).
#include <Eigen/Core>
#include <cmath>

namespace ogmp::tasks {

template <typename Out>
void write_phase(int phase, int horizon_steps, Out&& out) {
  const float angle = 2.0f * static_cast<float>(M_PI) * static_cast<float>(phase) /
                      static_cast<float>(horizon_steps);
  out[0] = std::sin(angle);
  out[1] = std::cos(angle);
}

}  // namespace ogmp::tasks
