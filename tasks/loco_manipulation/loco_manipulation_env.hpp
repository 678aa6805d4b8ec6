#pragma once
// Soccer (kick, stop) and move-box on the Bullet world pool, guided by the
// reach-manipulate-detach oracle (paper §IV; docs/reference-settings.md).
//
// Observation (17 + 2J), rewards (paper Table II) and metrics: the tables in
//   tasks/loco_manipulation/loco_manipulation_terms.hpp.
// Action (J): joint position targets q* = action_scale * a (+ default pose if
//   action_offset_default), clamped by the engine to the robot's action clamp.
// Rewards: weighted by [reward]; the regularisation terms only where the robot's section says so.
// Terminations: rho bounds per world axis against the current-phase reference (training only;
//   the object's only in detach), a fall (base below fall_height), an engine reset (unstable
//   world); truncation at the episode length.
// Success (at the end of an episode that ran to its time limit without falling):
//   kick  the robot stands within the detach threshold of the target and the ball has gone
//         at least success.kick_distance past the target along the heading;
//   stop  the robot stands within the detach threshold of the target and the ball rests
//         (speed <= success.stop_speed) within success.stop_radius of it;
//   box   the box's centre is within the detach threshold of the target.
#include <memory>
#include <vector>

#include "common/rng.hpp"
#include "engine/world_pool.hpp"
#include "oracle/reach_manipulate_detach.hpp"
#include "rl/vec_env.hpp"
#include "tasks/loco_manipulation/loco_manipulation_settings.hpp"
#include "tasks/step_driver.hpp"

namespace ogmp::tasks {

class LocoManipulationEnv final : public rl::VecEnv {
 public:
  // `physics` builds the pool that steps the worlds; empty: Bullet (engine::WorldPool), the only
  // one that checkpoints (save_state). Another (engine_mujoco/) is for evaluation.
  explicit LocoManipulationEnv(const LocoManipulationSettings& s,
                               engine::PhysicsPoolFactory physics = {});
  ~LocoManipulationEnv() override;

  const rl::EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t seed) override;
  void step(const Eigen::MatrixXf& actions) override { driver_.step(*this, actions, batch_); }
  const rl::StepBatch& batch() const override { return batch_; }
  void set_evaluation(bool on) override;
  // Exact: the task's per-env state as it is, the worlds replayed by the pool
  // (engine::WorldPool::save_state). A checkpoint of an older build, or one whose replay does
  // not reproduce its worlds, starts new episodes instead and says so.
  std::string save_state() const override;
  std::string load_state(std::string_view bytes) override;
  // Over MPI ranks: each rank's share kept whole; the same shares resume exactly, others start
  // new episodes (the legacy form of the state).
  std::string merge_states(const std::vector<std::string>& parts,
                           const std::vector<int>& envs) const override;
  std::string slice_state(std::string_view whole, int total, int first, int count) const override;

  rl::EnvTiming timing() const override { return driver_.timing; }

  const engine::PhysicsPool& pool() const { return *pool_; }
  // The Bullet pool, for what reads Bullet's worlds (replays of their shapes and body poses);
  // throws ogmp::Error when another engine steps them.
  const engine::WorldPool& bullet_pool() const;
  const oracle::ReachManipulateDetachOracle& oracle() const { return oracle_; }
  const Eigen::MatrixXf& target() const { return target_; }
  // The joint position targets of the last step, before the pool's action clamp (J x N).
  const Eigen::MatrixXf& joint_targets() const { return targets_; }
  const LocoManipulationSettings& settings() const { return s_; }
  // Seconds spent so far in physics and in the oracle, observation and reward code.
  double physics_seconds() const { return driver_.timing.physics; }
  double task_seconds() const { return driver_.timing.task; }

 private:
  friend class StepDriver;
  // The step driver's hooks (tasks/step_driver.hpp).
  void simulate(const Eigen::MatrixXf& actions);
  void prepare() { compute_robot_yaw(); }
  oracle::ReachManipulateDetachOracle& oracle_for_step() { return oracle_; }
  bool kernel(int e, Eigen::MatrixXf::ConstColXpr ref, int mode, float preference);
  void end_episode(int e, Eigen::MatrixXf::ColXpr metrics) const;
  int end_cause(int e, const rl::StepBatch& batch) const;  // a loco_manipulation::EndCause
  void begin_episodes(const rl::Mask& envs);
  void write_observations();
  // Multi-policy baseline: where an episode of a single mode's policy starts, and how it ends.
  void place_for_single_mode(int e, Rng& r, float heading);
  float start_speed(const Eigen::Vector2f& lo_hi, Rng& r) const;
  void end_on_transition(rl::StepBatch& batch, rl::Mask& done);

  void build_pool();
  void restart_episodes(uint64_t seed, uint64_t steps, bool evaluation);
  // Reads (ByteReader) or writes (ByteWriter) the per-env arrays, in one order for both.
  template <typename Io, typename Env>
  static void serialise(Io& io, Env& env);
  void compute_robot_yaw();
  oracle::RmdFeedback feedback() const;

  LocoManipulationSettings s_;
  rl::EnvSpec spec_;
  rl::StepBatch batch_;
  std::shared_ptr<const engine::RobotModel> robot_;
  engine::PhysicsPoolFactory physics_;
  std::unique_ptr<engine::PhysicsPool> pool_;
  oracle::ReachManipulateDetachOracle oracle_;
  StepDriver driver_;
  bool evaluation_ = false;
  uint64_t seed_ = 0;
  uint64_t steps_ = 0;  // control steps taken since construction (the resume seed derives from it)
  int num_joints_ = 0;
  std::vector<Rng> rng_;
  std::vector<engine::ResetPlacement> placements_;
  Eigen::MatrixXf targets_;      // joint targets sent to the pool (J x N)
  Eigen::MatrixXf target_;       // task target positions, world (2 x N)
  Eigen::ArrayXf heading_;       // (N)
  Eigen::ArrayXf robot_yaw_;     // (N)
  Eigen::MatrixXf torque_prev_;  // torques of the previous step (J x N)
  Eigen::ArrayXf default_pos_;   // (J)
  Eigen::ArrayXi contacts_in_manipulate_;
  rl::Mask rho_violated_, fell_, handed_over_;
  // The rho bound left in the last step, as its loco_manipulation::EndCause (axis and side), -1
  // inside every bound; read by end_cause().
  Eigen::ArrayXi rho_cause_;
};

}  // namespace ogmp::tasks
