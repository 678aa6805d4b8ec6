#include "app/mode_motion.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "tasks/loco_manipulation/loco_manipulation_env.hpp"

namespace ogmp::app {

ModeMotion::ModeMotion(std::vector<std::string> mode_names, double reference)
    : modes(std::move(mode_names)),
      steps(modes.size(), 0),
      base_speed_sum(modes.size(), 0.0),
      object_speed_sum(modes.size(), 0.0),
      approach_speed_sum(modes.size(), 0.0),
      reference_speed(reference) {}

void ModeMotion::add(int mode, double base_speed, double object_speed, double approach_speed) {
  const auto m = static_cast<size_t>(mode);
  ++steps[m];
  base_speed_sum[m] += base_speed;
  object_speed_sum[m] += object_speed;
  approach_speed_sum[m] += approach_speed;
}

double ModeMotion::mean(const std::vector<double>& sums, size_t mode) const {
  return steps[mode] > 0 ? sums[mode] / double(steps[mode]) : 0.0;
}

void ModeMotion::add_step(const engine::PoolState& st, const Eigen::MatrixXf& target,
                          const rl::StepBatch& b, const rl::Mask& counted) {
  for (Eigen::Index e = 0; e < counted.size(); ++e) {
    if (!counted(e) || b.terminated(e) || b.truncated(e)) continue;
    const int mode = b.mode_from(e);
    const Eigen::Vector2f base(st.base_pos(e, 0), st.base_pos(e, 1));
    const Eigen::Vector2f goal = mode == oracle::ReachManipulateDetachOracle::kReach
                                     ? Eigen::Vector2f(st.object_pos(e, 0), st.object_pos(e, 1))
                                     : Eigen::Vector2f(target.col(e));
    const Eigen::Vector2f v(st.base_lin_vel(e, 0), st.base_lin_vel(e, 1));
    const Eigen::Vector2f to = goal - base;
    const double approach = to.norm() > 1e-6f ? double(v.dot(to.normalized())) : 0.0;
    add(mode, v.norm(), std::hypot(st.object_lin_vel(e, 0), st.object_lin_vel(e, 1)), approach);
  }
}

void count_mode_motion(const rl::VecEnv& env, const rl::StepBatch& b, const rl::Mask& counted,
                       ModeMotion& out) {
  const auto* loco = dynamic_cast<const tasks::LocoManipulationEnv*>(&env);
  if (loco == nullptr) return;
  if (out.modes.empty()) out = ModeMotion(env.spec().mode_names, loco->oracle().params().speed);
  out.add_step(loco->pool().state(), loco->target(), b, counted);
}

void print_mode_motion(const ModeMotion& motion) {
  bool any = false;
  for (long long n : motion.steps) any = any || n > 0;
  if (!any) return;
  std::printf(
      "\n  %-14s %10s %12s %18s %14s   (m/s; the reference: %.2f in reach and "
      "manipulate)\n",
      "speed in mode", "steps", "base", "base towards goal", "object", motion.reference_speed);
  for (size_t m = 0; m < motion.modes.size(); ++m) {
    if (motion.steps[m] == 0) continue;
    std::printf("  %-14s %10lld %12.3f %18.3f %14.3f\n", motion.modes[m].c_str(), motion.steps[m],
                motion.base_speed(m), motion.approach_speed(m), motion.object_speed(m));
  }
}

nlohmann::json mode_motion_json(const ModeMotion& motion) {
  if (motion.modes.empty()) return nlohmann::json::object();
  nlohmann::json modes = nlohmann::json::object();
  for (size_t m = 0; m < motion.modes.size(); ++m) {
    modes[motion.modes[m]] = {{"steps", motion.steps[m]},
                              {"base_speed_m_per_s", motion.base_speed(m)},
                              {"base_approach_speed_m_per_s", motion.approach_speed(m)},
                              {"object_speed_m_per_s", motion.object_speed(m)}};
  }
  return {{"mode_motion", {{"reference_speed_m_per_s", motion.reference_speed}, {"modes", modes}}}};
}

}  // namespace ogmp::app
