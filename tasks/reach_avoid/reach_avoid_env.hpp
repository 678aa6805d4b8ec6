#pragma once
// The paper's reach-avoid example (§III) as a batched VecEnv.
//
// Robot: 2-D double integrator q'' = u, |u_i| <= max_accel, updated exactly over control_dt.
// Scene per episode (from the env's own random stream): start near the origin, a goal
// 4-5 m away in a random direction, a point obstacle near the straight path.
// Observation, rewards and metrics: the tables in tasks/reach_avoid/reach_avoid_terms.hpp
// (position, velocity, obstacle and goal relative to the robot, phase; reference tracking,
// preference, a penalty on failure terminations).
// Terminations: rho bound on the position (training only), collision; truncation at the limit.
#include <array>
#include <vector>

#include "common/config.hpp"
#include "common/rng.hpp"
#include "oracle/reach_avoid_oracle.hpp"
#include "rl/vec_env.hpp"
#include "tasks/reach_avoid/reach_avoid_terms.hpp"
#include "tasks/step_driver.hpp"

namespace ogmp::tasks {

// Every value comes from assets/tasks/reach-avoid.toml (the defaults live there only).
struct ReachAvoidSettings {
  int num_envs{};
  int first_env = 0;  // global index of env 0 (data-parallel ranks), not a config key
  float control_dt{};
  int max_episode_steps{};
  float max_accel{};
  float goal_distance_min{}, goal_distance_max{};
  float obstacle_fraction_min{}, obstacle_fraction_max{};
  float obstacle_lateral_std{};
  float start_position_std{};
  float collision_radius{};
  float goal_radius{};
  bool random_initial_episode_length{};
  oracle::ReachAvoidParams oracle;
  std::array<float, reach_avoid::kRewardTerms.size()>
      weights{};                                  // [reward], reach_avoid::kRewardTerms order
  float position_scale{}, velocity_scale{};       // the tracking kernels' exp scales
  Eigen::Vector2f rho = Eigen::Vector2f::Zero();  // [termination] rho, x and y (m)
  bool eval_rho_terminations = false;  // eval.rho_terminations: the rho bound also ends evaluations

  // Reads [env], [oracle], [reward] and [termination] with range checks.
  static ReachAvoidSettings from_config(const Config& c);
};

class ReachAvoidEnv final : public rl::VecEnv {
 public:
  static constexpr int kObsDim = observation_size(reach_avoid::kObservationSegments, 0);
  static constexpr int kActionDim = 2;

  explicit ReachAvoidEnv(const ReachAvoidSettings& s);

  const rl::EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t seed) override;
  void step(const Eigen::MatrixXf& actions) override { driver_.step(*this, actions, batch_); }
  const rl::StepBatch& batch() const override { return batch_; }
  void set_evaluation(bool on) override { evaluation_ = on; }
  std::string save_state() const override;
  std::string load_state(std::string_view bytes) override;
  std::string merge_states(const std::vector<std::string>& parts,
                           const std::vector<int>& envs) const override;
  std::string slice_state(std::string_view whole, int total, int first, int count) const override;
  rl::EnvTiming timing() const override { return driver_.timing; }

  // Read-only state for tests and tools (2 x N each).
  const Eigen::MatrixXf& position() const { return pos_; }
  const Eigen::MatrixXf& velocity() const { return vel_; }
  const Eigen::MatrixXf& obstacle() const { return obstacle_; }
  const Eigen::MatrixXf& goal() const { return goal_; }
  const oracle::ReachAvoidOracle& oracle() const { return oracle_; }
  // Places env e's scene by hand (tests); starts its episode afresh.
  void place(int e, const Eigen::Vector2f& start, const Eigen::Vector2f& obstacle,
             const Eigen::Vector2f& goal);

 private:
  friend class StepDriver;
  // The step driver's hooks (tasks/step_driver.hpp).
  void simulate(const Eigen::MatrixXf& actions);
  void prepare() {}
  oracle::ReachAvoidOracle& oracle_for_step() { return oracle_; }
  oracle::ReachAvoidFeedback feedback() const { return {pos_, obstacle_, goal_}; }
  bool kernel(int e, Eigen::MatrixXf::ConstColXpr ref, int mode, float preference);
  void end_episode(int e, Eigen::MatrixXf::ColXpr metrics) const;
  int end_cause(int e, const rl::StepBatch& batch) const;  // a reach_avoid::EndCause
  void begin_episodes(const rl::Mask& envs);
  void write_observations();
  void end_on_transition(rl::StepBatch&, rl::Mask&) {}  // a mode change never ends an episode here

  void sample_scene(int e);

  ReachAvoidSettings s_;
  rl::EnvSpec spec_;
  rl::StepBatch batch_;
  oracle::ReachAvoidOracle oracle_;
  StepDriver driver_;
  std::vector<Rng> rng_;
  bool evaluation_ = false;
  Eigen::MatrixXf pos_, vel_, obstacle_, goal_;  // 2 x N
  rl::Mask reached_goal_, collided_, rho_violated_;
  Eigen::ArrayXi rho_axis_;  // the rho bound's first axis outside in the last step (x 0, y 1), -1
};

}  // namespace ogmp::tasks
