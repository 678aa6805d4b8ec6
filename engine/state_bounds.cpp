#include "engine/state_bounds.hpp"

#include <cmath>

namespace ogmp::engine {

bool within_state_bounds(const PoolState& state, const SceneSpec& scene, int i) {
  const double max_p = scene.max_position, max_v = scene.max_linear_speed;
  auto within = [](const auto& row, double bound) {
    for (int k = 0; k < row.size(); ++k) {
      if (!(std::fabs(row(k)) <= bound)) return false;  // also false for NaN
    }
    return true;
  };
  return within(state.base_pos.row(i), max_p) && within(state.base_quat.row(i), 1.01) &&
         within(state.base_lin_vel.row(i), max_v) && within(state.base_ang_vel.row(i), 1e3) &&
         within(state.joint_pos.row(i), 1e3) &&
         within(state.joint_vel.row(i), scene.max_joint_speed) &&
         within(state.object_pos.row(i), max_p) && within(state.object_lin_vel.row(i), max_v) &&
         within(state.object_ang_vel.row(i), 1e4);
}

}  // namespace ogmp::engine
