#pragma once
// The loco-manipulation oracle (paper §IV-B; docs/reference-settings.md, "Oracle"): one hybrid
// automaton for soccer and for moving boxes.
//
// Modes and ranks: reach 0, manipulate 1, detach 2. Permitted jumps 0->1, 0->2, 1->0, 1->2, 2->1.
// Feedback lambda = [p_robot, p_object, p_target, t]. Guard regions from
//   reach distance  = |object_xy - robot_xy|
//   detach distance = |robot_xy - target_xy| (soccer) or |object_xy - target_xy| (box)
// R: reach > r_t;  M: reach <= r_t and detach > d_t;  D: reach <= r_t and detach <= d_t.
// References are linear interpolations over the horizon t_H (H + 1 samples, k = 0..H):
//   reach       base from its position at `speed` toward the object, yaw facing it
//   manipulate  the same toward the target
//   detach      kick: base holds the target, the ball rolls along the heading at kick_speed
//               stop: base holds the target, the ball is held where it is, at rest
//               box:  base holds where it is (yaw free), the box sits on the target
// Base height is the nominal height; the angular-velocity reference is zero.
#include "oracle/hybrid_automaton.hpp"
#include "oracle/reference_window.hpp"

namespace ogmp::oracle {

enum class DetachVariant { kKick, kStop, kBox };

// The task's config sets every field (assets/tasks/loco_manipulation.toml holds the defaults).
struct RmdParams {
  DetachVariant variant = DetachVariant::kKick;
  float reach_threshold{};   // r_t (m)
  float detach_threshold{};  // d_t (m)
  float speed{};             // base reference speed in reach and manipulate (m/s)
  float kick_speed{};        // ball reference speed after a kick (m/s)
  float nominal_height{};    // base z reference (m)
  float object_height{};     // object COM z reference in detach (ball radius, box h/2)
  float horizon_s{};         // t_H
  int horizon_steps{};       // H (30 Hz control)
  int ranks[3] = {};         // reach, manipulate, detach
};

// Environment feedback, world frame, one column (or entry) per env.
struct RmdFeedback {
  Eigen::Ref<const Eigen::MatrixXf> robot_pos;   // base position (3 x N)
  Eigen::Ref<const Eigen::ArrayXf> robot_yaw;    // base yaw (N)
  Eigen::Ref<const Eigen::MatrixXf> object_pos;  // object position (3 x N)
  Eigen::Ref<const Eigen::MatrixXf> target;      // target position (2 x N)
  Eigen::Ref<const Eigen::ArrayXf> heading;      // task heading (N), for kick and stop
};

class ReachManipulateDetachOracle {
 public:
  enum Mode : int { kReach = 0, kManipulate = 1, kDetach = 2 };
  // Layout of one reference sample (x^Xi of the paper).
  static constexpr int kBasePos = 0;      // 3
  static constexpr int kBaseQuat = 3;     // 4, w x y z, yaw only
  static constexpr int kBaseLinVel = 7;   // 3
  static constexpr int kBaseAngVel = 10;  // 3, always zero
  static constexpr int kObjectPos = 13;   // 3
  static constexpr int kObjectVel = 16;   // 3
  static constexpr int kRefDim = 19;

  ReachManipulateDetachOracle(const RmdParams& params, int num_envs);

  void begin(const Mask& envs, const RmdFeedback& fb);
  void advance_phase() { automaton_.advance_phase(); }
  // The batched kernel: guard regions, permitted jumps, replanning of switched or expired envs.
  void update(const RmdFeedback& fb);

  void distances(const RmdFeedback& fb, Eigen::ArrayXf& reach, Eigen::ArrayXf& detach) const;
  void region(const RmdFeedback& fb, ModeArray& out) const;

  // Each env's reference at its current phase (19 x N).
  const Eigen::MatrixXf& current_reference();

  const HybridAutomaton& automaton() const { return automaton_; }
  HybridAutomaton& automaton() { return automaton_; }
  const ReferenceWindow& window() const { return window_; }
  ReferenceWindow& mutable_window() { return window_; }
  const RmdParams& params() const { return params_; }

 private:
  void plan(const Mask& envs, const RmdFeedback& fb);

  RmdParams params_;
  HybridAutomaton automaton_;
  ReferenceWindow window_;
  ModeArray region_;
  Eigen::ArrayXf reach_dist_, detach_dist_;
  Eigen::MatrixXf current_;
};

ModeGraph reach_manipulate_detach_modes(const RmdParams& params);

}  // namespace ogmp::oracle
