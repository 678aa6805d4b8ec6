#pragma once
// The paper's reach-avoid example (§III) as a batched VecEnv.
//
// Robot: 2-D double integrator q'' = u, |u_i| <= max_accel, updated exactly over control_dt.
// Scene per episode (from the env's own random stream): start near the origin, a goal
// 4-5 m away in a random direction, a point obstacle near the straight path.
// Observation (10): robot position (2), velocity (2), obstacle - robot (2), goal - robot (2),
//                   sin and cos of 2 pi phase / H (2).
// Rewards: reference position and velocity tracking (exp kernels) + preference + a penalty
//          on failure terminations.
// Terminations: rho bound on the position (training only), collision; truncation at the limit.
#include <vector>

#include "common/config.hpp"
#include "common/rng.hpp"
#include "oracle/reach_avoid_oracle.hpp"
#include "rl/vec_env.hpp"

namespace ogmp::tasks {

struct ReachAvoidSettings {
  int num_envs = 512;
  float control_dt = 0.1f;
  int max_episode_steps = 100;
  float max_accel = 3.0f;
  float goal_distance_min = 4.0f, goal_distance_max = 5.0f;
  float obstacle_fraction_min = 0.35f, obstacle_fraction_max = 0.65f;
  float obstacle_lateral_std = 0.25f;
  float start_position_std = 0.2f;
  float collision_radius = 0.3f;
  float goal_radius = 0.3f;
  bool random_initial_episode_length = true;
  oracle::ReachAvoidParams oracle;
  float position_weight = 0.5f, position_scale = 2.0f;
  float velocity_weight = 0.5f, velocity_scale = 1.0f;
  float preference_weight = 5.0f;
  float termination_weight = 0.0f;  // penalty on a failure (collision or rho bound)
  Eigen::Vector2f rho{0.5f, 0.5f};

  // Reads [env], [oracle], [reward] and [termination] with range checks.
  static ReachAvoidSettings from_config(const Config& c);
};

class ReachAvoidEnv final : public rl::VecEnv {
 public:
  enum RewardTerm { kPosition = 0, kVelocity, kPreference, kTermination, kNumTerms };
  enum Metric { kSuccess = 0, kCollision, kGoalReached, kBoundViolation, kNumMetrics };
  static constexpr int kObsDim = 10;
  static constexpr int kActionDim = 2;

  explicit ReachAvoidEnv(const ReachAvoidSettings& s);

  const rl::EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t seed) override;
  void step(const Eigen::MatrixXf& actions) override;
  const rl::StepBatch& batch() const override { return batch_; }
  void set_evaluation(bool on) override { evaluation_ = on; }
  std::string save_state() const override;
  void load_state(std::string_view bytes) override;
  rl::EnvTiming timing() const override { return timing_; }

  // Read-only state for tests and tools (2 x N each).
  const Eigen::MatrixXf& position() const { return pos_; }
  const Eigen::MatrixXf& velocity() const { return vel_; }
  const Eigen::MatrixXf& obstacle() const { return obstacle_; }
  const Eigen::MatrixXf& goal() const { return goal_; }
  const oracle::ReachAvoidOracle& oracle() const { return oracle_; }
  // Places env e's scene by hand (tests); starts its episode afresh.
  void place(int e, const Eigen::Vector2f& start, const Eigen::Vector2f& obstacle, const Eigen::Vector2f& goal);

 private:
  void sample_scene(int e);
  void begin_episodes(const rl::Mask& envs);
  void write_observations();

  ReachAvoidSettings s_;
  rl::EnvSpec spec_;
  rl::StepBatch batch_;
  oracle::ReachAvoidOracle oracle_;
  std::vector<Rng> rng_;
  bool evaluation_ = false;
  Eigen::MatrixXf pos_, vel_, obstacle_, goal_;  // 2 x N
  Eigen::ArrayXi episode_step_;
  rl::Mask reached_goal_, done_;
  Eigen::ArrayXf preference_;
  rl::EnvTiming timing_;
};

}  // namespace ogmp::tasks
