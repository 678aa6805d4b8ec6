#pragma once
// What the world-pool tests share (world_pool_test.cpp, world_pool_resume_test.cpp): a scene
// with joint randomisation at reset, joint targets that wiggle around the default pose so envs
// differ and contacts come and go, masks of every k-th env, and bitwise comparisons of states.
#include <cmath>
#include <cstring>
#include <string>

#include "engine/world_pool.hpp"
#include "tests/support/task_scene.hpp"

namespace ogmp::engine::test {

// The tasks' scene of `robot` and `object` with resets at the default pose + U(-0.1, 0.1) rad.
inline SceneSpec randomised_scene(const std::string& robot, const std::string& object) {
  SceneSpec scene = ogmp::test::task_scene(robot, object);
  scene.joint_offset_range = 0.1;
  return scene;
}

// Default pose plus `amplitude` (rad) times a per-env, per-step, per-joint sine.
inline RowArrayXXf wiggle(const WorldPool& pool, int step, double amplitude) {
  RowArrayXXf t(pool.num_envs(), pool.num_joints());
  for (int i = 0; i < pool.num_envs(); ++i) {
    for (int j = 0; j < pool.num_joints(); ++j) {
      t(i, j) = float(pool.robot().default_joint_pos(j) +
                      amplitude * std::sin(0.1 * step + 0.7 * i + 1.3 * j));
    }
  }
  return t;
}

// Envs first, first + stride, ... of n.
inline EnvMask every(int n, int stride, int first) {
  EnvMask m = EnvMask::Zero(n);
  for (int i = first; i < n; i += stride) m(i) = true;
  return m;
}

template <typename A>
bool same_bits(const A& a, const A& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(*a.data()) * a.size()) == 0;
}

// Every array of the two states, bit for bit.
inline bool same_state(const PoolState& a, const PoolState& b) {
  return same_bits(a.base_pos, b.base_pos) && same_bits(a.base_quat, b.base_quat) &&
         same_bits(a.base_lin_vel, b.base_lin_vel) && same_bits(a.base_ang_vel, b.base_ang_vel) &&
         same_bits(a.joint_pos, b.joint_pos) && same_bits(a.joint_vel, b.joint_vel) &&
         same_bits(a.joint_torque, b.joint_torque) && same_bits(a.object_pos, b.object_pos) &&
         same_bits(a.object_quat, b.object_quat) && same_bits(a.object_lin_vel, b.object_lin_vel) &&
         same_bits(a.object_ang_vel, b.object_ang_vel) &&
         same_bits(a.foot_contact, b.foot_contact) &&
         same_bits(a.object_contact, b.object_contact) &&
         same_bits(a.contact_onsets, b.contact_onsets) && same_bits(a.engine_reset, b.engine_reset);
}

}  // namespace ogmp::engine::test
