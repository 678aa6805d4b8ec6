#pragma once
// What every MuJoCo model of a robot is checked against before it steps: the RobotModel's
// actuated joints (by name, with the URDF's limits) and its mass, and a free base joint first.
// Shared by the MuJoCo physics pool (engine_mujoco/mujoco_pool.hpp) and the benchmark's MuJoCo
// peer (bench/mujoco/mujoco_peer.hpp), so both map joints the same way and refuse the same
// mismatches. Also the owner of an mjModel and its mjData, so that a constructor that throws
// part-way frees what it made.
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "engine/robot_model.hpp"

namespace ogmp::engine_mujoco {

struct MujocoHandles {
  mjModel* model = nullptr;
  std::vector<mjData*> data;  // one per env
  MujocoHandles() = default;
  MujocoHandles(const MujocoHandles&) = delete;
  MujocoHandles& operator=(const MujocoHandles&) = delete;
  ~MujocoHandles();
};

// Where each RobotModel joint (in RobotModel order) lives in the model's qpos and qvel.
struct RobotJointMap {
  std::vector<int> qpos_adr, dof_adr;
};

// Finds every actuated joint of `robot` by name in `m` and checks its range against the URDF's
// (to 1e-6); checks that joint 0 is a free joint at qpos 0 (the floating base). Throws
// ogmp::Error starting with `where` and naming the joint otherwise.
RobotJointMap map_robot_joints(const mjModel* m, const engine::RobotModel& robot,
                               const std::string& where);

// The mass of every body but the world and `object_body` (-1: none), checked against the URDF's
// total to 0.1 %; throws ogmp::Error starting with `where` otherwise.
double checked_robot_mass(const mjModel* m, const engine::RobotModel& robot, int object_body,
                          const std::string& where);

}  // namespace ogmp::engine_mujoco
