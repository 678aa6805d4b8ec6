#pragma once
// The paper's reach-avoid oracle (§III): a 2-D point robot, a point obstacle and a goal.
// Modes: reach (generate references toward the goal) and avoid (around the obstacle).
// Guard: reach while the obstacle is at least delta away, avoid otherwise.
// References integrate the mode's velocity field forward over t_H (explicit Euler, H steps):
//   reach: straight toward the goal at constant speed, slowing to rest inside goal_slow_radius.
//   avoid: along the obstacle's tangent on the goal's side, tilted outward; straight to the
//          goal once the goal lies away from the obstacle.
#include "oracle/hybrid_automaton.hpp"
#include "oracle/reference_window.hpp"

namespace ogmp::oracle {

// The task's [oracle] section sets every field (assets/tasks/reach-avoid.toml holds the defaults).
struct ReachAvoidParams {
  float speed{};             // reference speed (m/s)
  float avoid_distance{};    // delta: switch to avoid when the obstacle is closer (m)
  float goal_slow_radius{};  // reach field slows down linearly inside this radius (m)
  float avoid_outward{};     // weight of the outward direction in the avoid field
  float horizon_s{};         // t_H
  int horizon_steps{};       // H
  int reach_rank{};
  int avoid_rank{};
};

// Environment feedback lambda_t (2 x N each, world frame).
struct ReachAvoidFeedback {
  const Eigen::MatrixXf& robot;
  const Eigen::MatrixXf& obstacle;
  const Eigen::MatrixXf& goal;
};

class ReachAvoidOracle {
 public:
  enum Mode : int { kReach = 0, kAvoid = 1 };
  // Reference state: position (2) then velocity (2).
  static constexpr int kRefDim = 4;

  ReachAvoidOracle(const ReachAvoidParams& params, int num_envs);

  // Starts episodes for the selected envs: mode from the guard region, fresh windows.
  void begin(const Mask& envs, const ReachAvoidFeedback& fb);
  void advance_phase() { automaton_.advance_phase(); }
  // Guard regions, jumps and replanning for all envs.
  void update(const ReachAvoidFeedback& fb);

  // Desired mode per env from the guard regions.
  void region(const ReachAvoidFeedback& fb, ModeArray& out) const;
  // Velocity field of `mode` at points q (2 x N) for every env.
  void velocity_field(int mode, const Eigen::MatrixXf& q, const ReachAvoidFeedback& fb,
                      Eigen::MatrixXf& out) const;

  // Each env's reference at its current phase (4 x N).
  const Eigen::MatrixXf& current_reference();

  const HybridAutomaton& automaton() const { return automaton_; }
  HybridAutomaton& automaton() { return automaton_; }
  const ReferenceWindow& window() const { return window_; }
  ReferenceWindow& mutable_window() { return window_; }  // for restoring saved state
  const ReachAvoidParams& params() const { return params_; }

 private:
  void plan(const Mask& envs, const ReachAvoidFeedback& fb);

  ReachAvoidParams params_;
  HybridAutomaton automaton_;
  ReferenceWindow window_;
  ModeArray region_;
  Eigen::MatrixXf q_, qdot_, current_;
};

ModeGraph reach_avoid_modes(const ReachAvoidParams& params);

}  // namespace ogmp::oracle
