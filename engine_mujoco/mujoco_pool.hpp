#pragma once
// The engine's physics-pool interface (engine/physics_pool.hpp) on MuJoCo 2.2 (Debian's
// libmujoco): one mjModel of the env's MJCF (engine_mujoco/mjcf_scene.hpp) and one mjData per
// env, stepped in parallel with tbb::parallel_for, so that a policy trained on the Bullet pool
// runs unchanged with MuJoCo stepping its robot and object (sim-to-sim, `ogmp eval --physics
// mujoco`). The same control as WorldPool: at each of `decimation` substeps of the scene's dt,
// the engine's explicit PD (engine/pd_actuator.hpp) towards the clamped targets into
// qfrc_applied, the object's drag and the robot's body damping (SceneSpec::link_damping) into
// xfrc_applied, then MuJoCo's step. The same PoolState:
// base-link and object-link frames, COM velocity of the object, contact flags and onsets from
// the contacts within 5 mm after each substep, as Bullet's manifold points.
//
// Evaluation only: a world's state is not checkpointed (save_state/load_state throw).
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/rng.hpp"
#include "engine/joint_chatter.hpp"
#include "engine/physics_pool.hpp"

namespace ogmp::engine_mujoco {

class MujocoPool final : public engine::PhysicsPool {
 public:
  // Builds the env's MJCF from `robot_mjcf` (default: the robot's bench/mujoco/<robot>.xml) and
  // checks it against the scene's robot: the same actuated joints and limits and the same mass
  // (to 0.1 %); throws ogmp::Error naming the file and the mismatch otherwise.
  MujocoPool(engine::SceneSpec scene, int num_envs, uint64_t seed, int first_env = 0,
             std::filesystem::path robot_mjcf = {});
  ~MujocoPool() override;
  MujocoPool(const MujocoPool&) = delete;
  MujocoPool& operator=(const MujocoPool&) = delete;

  void step(const float* joint_targets) override;
  void reset(const engine::EnvMask& mask,
             std::span<const engine::ResetPlacement> placements) override;
  void reset_all();

  const engine::PoolState& state() const override { return state_; }
  const engine::PoolCounters& counters() const override { return counters_; }
  const engine::SceneSpec& scene() const override { return scene_; }
  int num_envs() const override { return num_envs_; }
  std::string_view physics_name() const override { return "mujoco"; }

  void record_history() override {}
  std::string save_state() const override;
  void load_state(std::string_view bytes) override;

  // MuJoCo's version string (mj_versionString) and the env's MJCF as compiled from.
  static std::string version();
  const std::string& mjcf() const { return mjcf_; }

 private:
  struct Handles;
  void step_env(int i, const float* targets);
  void reset_env(int i, engine::ResetPlacement placement);  // by value: may alias placements_
  void write_state(int i);
  bool is_sane(int i) const;

  engine::SceneSpec scene_;
  int num_envs_ = 0;
  int num_joints_ = 0;
  std::string mjcf_;
  std::unique_ptr<Handles> h_;           // mjModel and one mjData per env
  std::vector<int> qpos_adr_, dof_adr_;  // per RobotModel joint
  int object_body_ = -1, object_qpos_ = -1, object_dof_ = -1;
  Eigen::Vector3d object_com_ = Eigen::Vector3d::Zero();  // COM in the object's link frame
  std::vector<int> damped_bodies_;  // the robot's bodies, where the scene damps them
  std::vector<int8_t> geom_kind_;   // per geom: 0 robot, 1 object, 2 ground
  std::vector<int8_t> geom_foot_;   // per geom: foot index, -1 if not a foot
  std::vector<Rng> rngs_;
  std::vector<engine::ResetPlacement> placements_;
  std::vector<int> bad_warnings_;  // per env: MuJoCo's automatic resets seen
  engine::PoolState state_;
  engine::RowArrayXXf clamped_targets_;  // (N x J)
  Eigen::Array<uint64_t, Eigen::Dynamic, 1> unstable_count_;
  std::vector<engine::ChatterTrace> chatter_;  // per env and joint: the chatter measure's past
  engine::PoolCounters counters_;
};

// The factory for tasks (tasks::make_env): MuJoCo pools of the robots' bench MJCFs.
engine::PhysicsPoolFactory mujoco_pool_factory();

}  // namespace ogmp::engine_mujoco
