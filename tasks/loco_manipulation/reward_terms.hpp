#pragma once
// The reward terms of the paper's Table II with the normalising constants of the reference
// implementation (docs/reference-settings.md, "Rewards"), one function per term, unweighted. Norms
// are 3-D L2 norms in the world frame; "normalised" terms divide by the robot's tau_max or
// qdot_max. Weights are applied by the task from its config.
#include <Eigen/Core>
#include <cmath>

namespace ogmp::tasks::rewards {

// exp(-5 |p - p_ref|)                                           base position (weight 0.3)
inline float base_position(const Eigen::Vector3f& p, const Eigen::Vector3f& p_ref) {
  return std::exp(-5.0f * (p - p_ref).norm());
}
// exp(-5 (1 - <q, q_ref>^2)), quaternions w x y z               base orientation (0.3)
inline float base_orientation(const Eigen::Vector4f& q, const Eigen::Vector4f& q_ref) {
  const float d = q.dot(q_ref);
  return std::exp(-5.0f * (1.0f - d * d));
}
// exp(-2 |v - v_ref|)                                           base linear velocity (0.15)
inline float base_linear_velocity(const Eigen::Vector3f& v, const Eigen::Vector3f& v_ref) {
  return std::exp(-2.0f * (v - v_ref).norm());
}
// exp(-2 |w - 0|)                                               base angular velocity (0.15)
inline float base_angular_velocity(const Eigen::Vector3f& w) {
  return std::exp(-2.0f * w.norm());
}

// exp(-10 |tau| / tau_max)                                      torque magnitude (0.1,
// regularisation)
template <typename V>
float torque_magnitude(const V& tau, float tau_max) {
  return std::exp(-10.0f * tau.matrix().norm() / tau_max);
}
// exp(-10 |tau - tau_prev| / tau_max)                           torque rate (0.1, regularisation)
template <typename V, typename W>
float torque_rate(const V& tau, const W& tau_prev, float tau_max) {
  return std::exp(-10.0f * (tau - tau_prev).matrix().norm() / tau_max);
}
// exp(-10 |qdot| / qdot_max)                                    joint velocity (0.1,
// regularisation)
template <typename V>
float joint_velocity(const V& qdot, float qdot_max) {
  return std::exp(-10.0f * qdot.matrix().norm() / qdot_max);
}
// sum_i |q_i - q_i^default|  (L1, no exp)                       default joint position (-0.1)
template <typename V, typename W>
float default_joint_deviation(const V& q, const W& q_default) {
  return (q - q_default).abs().sum();
}

// [mode == manipulate] [|p_obj - p_base| <= radius]           object proximity (0.5)
inline float object_proximity(const Eigen::Vector3f& object, const Eigen::Vector3f& base,
                              float radius, bool manipulating) {
  return manipulating && (object - base).norm() <= radius ? 1.0f : 0.0f;
}
// [mode >= detach] exp(-2 |p_obj - p_obj_ref|)                 object position (1.0)
inline float object_position(const Eigen::Vector3f& p, const Eigen::Vector3f& p_ref,
                             bool detaching) {
  return detaching ? std::exp(-2.0f * (p - p_ref).norm()) : 0.0f;
}
// [mode >= detach] exp(-2 |v_obj - v_obj_ref|)                 object linear velocity (1.0)
inline float object_velocity(const Eigen::Vector3f& v, const Eigen::Vector3f& v_ref,
                             bool detaching) {
  return detaching ? std::exp(-2.0f * (v - v_ref).norm()) : 0.0f;
}
// [mode == manipulate] [|v_obj| <= 0.05]                       object rest penalty (-0.5)
inline float object_at_rest(const Eigen::Vector3f& v, bool manipulating) {
  return manipulating && v.norm() <= 0.05f ? 1.0f : 0.0f;
}

}  // namespace ogmp::tasks::rewards
