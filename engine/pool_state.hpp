#pragma once
// The pool's per-env state as structure-of-arrays: one contiguous array per quantity, one row
// per env (row-major, so env i's slice of every array is contiguous and a worker thread only
// ever writes its own rows). Written by WorldPool::step/reset, read-only for everyone else.
//
// Frames: "world" is the env's own world frame (every env has its own origin); "base" is the
// robot's URDF base-link frame (not its COM). Quaternions are (w, x, y, z).
#include <Eigen/Core>
#include <cstdint>

namespace ogmp::engine {

template <int Cols>
using RowArray = Eigen::Array<float, Eigen::Dynamic, Cols, Eigen::RowMajor>;
using RowArrayXXf = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowArrayXXu8 = Eigen::Array<uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ArrayXu8 = Eigen::Array<uint8_t, Eigen::Dynamic, 1>;

// The shape column stays aligned, as in MuJoCo's mjdata.h.
// clang-format off
struct PoolState {
  // Robot base -------------------------------------------------------------------------------
  RowArray<3>  base_pos;            // base-link origin, world                         (N x 3)
  RowArray<4>  base_quat;           // base orientation, world, w x y z                (N x 4)
  RowArray<3>  base_lin_vel;        // base-link origin velocity, world                (N x 3)
  RowArray<3>  base_ang_vel;        // base angular velocity, world                    (N x 3)
  RowArray<3>  base_lin_vel_local;  // the same in the base frame                      (N x 3)
  RowArray<3>  base_ang_vel_local;  // the same in the base frame                      (N x 3)
  RowArray<3>  projected_gravity;   // unit gravity direction in the base frame        (N x 3)
  // Joints (actuated order, RobotModel::joint_names) -----------------------------------------
  RowArrayXXf  joint_pos;           // rad or m                                        (N x J)
  RowArrayXXf  joint_vel;           // rad/s or m/s                                    (N x J)
  RowArrayXXf  joint_torque;        // applied in the last substep (PD + friction)     (N x J)
  RowArrayXXu8 joint_at_limit;      // the last substep's PD torque was clipped to the
                                    // motor's limit, 0/1 (a diagnostic: not saved with
                                    // the pool's state, rebuilt by the next step)     (N x J)
  RowArrayXXf  joint_chatter;       // mean period-two zigzag of the joint velocity over
                                    // the step's substeps, rad/s (engine/joint_chatter.hpp;
                                    // a diagnostic, not saved)                        (N x J)
  // Object (zeros when the scene has none) ---------------------------------------------------
  RowArray<3>  object_pos;          // object link origin, world                       (N x 3)
  RowArray<4>  object_quat;         // world, w x y z                                  (N x 4)
  RowArray<3>  object_lin_vel;      // COM velocity, world                             (N x 3)
  RowArray<3>  object_ang_vel;      // world                                           (N x 3)
  // Contacts ---------------------------------------------------------------------------------
  RowArrayXXu8 foot_contact;        // foot f touches the terrain after the step, 0/1  (N x F)
  ArrayXu8     object_contact;      // robot touches the object after the step, 0/1    (N)
  Eigen::ArrayXi contact_onsets;    // robot-object contacts begun during the step:
                                    // substeps where touching went 0 -> 1             (N)
  // Health -----------------------------------------------------------------------------------
  ArrayXu8     engine_reset;        // 1: the world went non-finite or out of bounds in
                                    // this step and was reset (treat as a termination) (N)

  void resize(int num_envs, int num_joints, int num_feet);
};
// clang-format on

// Totals since construction, summed over envs in index order.
struct PoolCounters {
  uint64_t steps = 0;            // calls to step()
  uint64_t env_steps = 0;        // steps x envs
  uint64_t substeps = 0;         // env steps x decimation
  uint64_t resets = 0;           // envs reset by reset()
  uint64_t unstable_resets = 0;  // envs reset by the engine because they went insane
};

}  // namespace ogmp::engine
