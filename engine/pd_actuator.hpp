#pragma once
// Explicit joint-space PD with the DC-motor model of the reference's IdentifiedActuator
// (docs/reference-settings.md, "Observations and actions"): tau = clip(Kp (q* - q) - Kd qdot) - fs
// tanh(qdot / 0.1) - fd qdot, where the clip is the effort limit, narrowed by the torque-speed line
// when a stall torque
// ("saturation") is given, as in Isaac Lab's DCMotor:
//   tau_hi = clamp(sat (1 - qdot / v_max), 0, effort), tau_lo = clamp(sat (-1 - qdot / v_max),
//   -effort, 0).
#include <algorithm>
#include <cmath>

#include "engine/robot_model.hpp"

namespace ogmp::engine {

// Isaac Lab's friction activation velocity (docs/robots.md, Berkeley Humanoid): rad/s.
inline constexpr double kFrictionActivationVelocity = 0.1;

// `at_limit` is set to whether the PD torque was clipped (the effort limit or the torque-speed
// line): the motor gave all it could, and more stiffness would not have changed the torque.
inline double pd_torque(const JointActuator& a, double target, double q, double qdot,
                        bool& at_limit) {
  double hi = a.effort, lo = -a.effort;
  if (a.saturation > 0 && a.velocity_limit > 0) {
    hi = std::clamp(a.saturation * (1.0 - qdot / a.velocity_limit), 0.0, a.effort);
    lo = std::clamp(a.saturation * (-1.0 - qdot / a.velocity_limit), -a.effort, 0.0);
  }
  const double pd = a.kp * (target - q) - a.kd * qdot;
  at_limit = pd > hi || pd < lo;
  double tau = std::clamp(pd, lo, hi);
  if (a.static_friction > 0)
    tau -= a.static_friction * std::tanh(qdot / kFrictionActivationVelocity);
  tau -= (a.dynamic_friction + a.damping) * qdot;  // motor friction + passive URDF damping
  return tau;
}

inline double pd_torque(const JointActuator& a, double target, double q, double qdot) {
  bool at_limit = false;
  return pd_torque(a, target, q, qdot, at_limit);
}

}  // namespace ogmp::engine
