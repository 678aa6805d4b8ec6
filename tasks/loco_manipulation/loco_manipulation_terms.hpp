#pragma once
// The loco-manipulation tasks (soccer kick and stop, move box) as tables: their reward terms
// (paper Table II), observation segments and episode metrics, each named once here
// (tasks/term_table.hpp). The unweighted reward functions are in reward_terms.hpp.
#include <Eigen/Core>
#include <array>
#include <string_view>
#include <utility>

#include "engine/pool_state.hpp"
#include "oracle/reach_manipulate_detach.hpp"
#include "tasks/loco_manipulation/reward_terms.hpp"
#include "tasks/phase_clock.hpp"
#include "tasks/term_table.hpp"

namespace ogmp::tasks::loco_manipulation {

using Rmd = oracle::ReachManipulateDetachOracle;
// Env e's joint quantities as rows of the pool's arrays, read in place (J).
using JointRow = decltype(std::declval<const engine::RowArrayXXf&>().row(0).transpose());
using TorqueColumn = decltype(std::declval<Eigen::MatrixXf&>().col(0).array());
using ReferenceSample = Eigen::MatrixXf::ConstColXpr;

// One env's step, as the reward terms see it (world frame).
struct StepInputs {
  Eigen::Vector3f base_pos, base_lin_vel, base_ang_vel;
  Eigen::Vector4f base_quat, base_quat_ref;  // the reference's, or yaw-free in a box's detach
  Eigen::Vector3f object_pos, object_vel;
  ReferenceSample ref;  // the oracle's sample at the current phase (Rmd::kRefDim)
  JointRow torque, joint_vel, joint_pos;
  TorqueColumn torque_prev;  // the previous step's torques
  const Eigen::ArrayXf& default_joint_pos;
  float tau_max, qdot_max, proximity_radius;
  float preference;  // the oracle's preference term, -1 or 0
  bool manipulating, detaching;
};

// Paper Table II; the weights (config [reward]) carry the sign.
inline constexpr std::array<RewardTerm<StepInputs>, 13> kRewardTerms{{
    {"base_position", "reward.base_position",
     [](const StepInputs& in) {
       return rewards::base_position(in.base_pos, in.ref.segment<3>(Rmd::kBasePos));
     }},
    {"base_orientation", "reward.base_orientation",
     [](const StepInputs& in) {
       return rewards::base_orientation(in.base_quat, in.base_quat_ref);
     }},
    {"base_linear_velocity", "reward.base_linear_velocity",
     [](const StepInputs& in) {
       return rewards::base_linear_velocity(in.base_lin_vel, in.ref.segment<3>(Rmd::kBaseLinVel));
     }},
    {"base_angular_velocity", "reward.base_angular_velocity",
     [](const StepInputs& in) { return rewards::base_angular_velocity(in.base_ang_vel); }},
    {"torque_magnitude", "reward.torque_magnitude",
     [](const StepInputs& in) { return rewards::torque_magnitude(in.torque, in.tau_max); }, true},
    {"torque_rate", "reward.torque_rate",
     [](const StepInputs& in) {
       return rewards::torque_rate(in.torque, in.torque_prev, in.tau_max);
     },
     true},
    {"joint_velocity", "reward.joint_velocity",
     [](const StepInputs& in) { return rewards::joint_velocity(in.joint_vel, in.qdot_max); }, true},
    {"default_joint_position", "reward.default_joint_position",
     [](const StepInputs& in) {
       return rewards::default_joint_deviation(in.joint_pos, in.default_joint_pos);
     },
     true},
    {"preference", "reward.preference",
     [](const StepInputs& in) { return in.preference < 0.0f ? 1.0f : 0.0f; }},
    {"object_proximity", "reward.object_proximity",
     [](const StepInputs& in) {
       return rewards::object_proximity(in.object_pos, in.base_pos, in.proximity_radius,
                                        in.manipulating);
     }},
    {"object_position", "reward.object_position",
     [](const StepInputs& in) {
       return rewards::object_position(in.object_pos, in.ref.segment<3>(Rmd::kObjectPos),
                                       in.detaching);
     }},
    {"object_velocity", "reward.object_velocity",
     [](const StepInputs& in) {
       return rewards::object_velocity(in.object_vel, in.ref.segment<3>(Rmd::kObjectVel),
                                       in.detaching);
     }},
    {"object_rest", "reward.object_rest",
     [](const StepInputs& in) { return rewards::object_at_rest(in.object_vel, in.manipulating); }},
}};

// The whole batch, as the observation segments see it.
struct ObservationInputs {
  const engine::PoolState& state;
  const Eigen::MatrixXf& target;  // task targets, world xy (2 x N)
  const Eigen::ArrayXi& phase;
  int horizon_steps;
};

// 17 + 2J entries (docs/reference-settings.md, "Observations"); velocities in the world frame.
inline constexpr std::array<ObservationSegment<ObservationInputs>, 9> kObservationSegments{{
    {"base_z", entries(1),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o[0] = in.state.base_pos(e, 2);
     }},
    {"base_quat", entries(4),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = in.state.base_quat.row(e).transpose();
     }},
    {"joint_pos", per_joint(1),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = in.state.joint_pos.row(e).transpose();
     }},
    {"base_lin_vel", entries(3),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = in.state.base_lin_vel.row(e).transpose();
     }},
    {"base_ang_vel", entries(3),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = in.state.base_ang_vel.row(e).transpose();
     }},
    {"joint_vel", per_joint(1),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = in.state.joint_vel.row(e).transpose();
     }},
    {"object_relative_xy", entries(2),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = (in.state.object_pos.row(e).head<2>() - in.state.base_pos.row(e).head<2>()).transpose();
     }},
    {"target_relative_xy", entries(2),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = in.target.col(e) - in.state.base_pos.row(e).head<2>().transpose().matrix();
     }},
    {"phase", entries(2),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       write_phase(in.phase[e], in.horizon_steps, o);
     }},
}};

// A finished episode, as the metrics see it.
struct EpisodeInputs {
  bool completed;  // ran to the time limit
  bool success;    // its final state meets the task's success criteria (episode_success.hpp)
  bool fell, rho_violated, unstable;
  bool reached_detach;  // the highest rank reached is the detach mode's
  int contacts;         // robot-object contact onsets while in manipulate
};

inline constexpr std::array<EpisodeMetric<EpisodeInputs>, 6> kEpisodeMetrics{{
    {"success", rl::MetricKind::kSuccess,
     [](const EpisodeInputs& in) { return in.completed && in.success ? 1.0f : 0.0f; }},
    {"fall", rl::MetricKind::kRate, [](const EpisodeInputs& in) { return in.fell ? 1.0f : 0.0f; }},
    {"contacts", rl::MetricKind::kCount,
     [](const EpisodeInputs& in) { return static_cast<float>(in.contacts); }},
    {"reached_detach", rl::MetricKind::kRate,
     [](const EpisodeInputs& in) { return in.reached_detach ? 1.0f : 0.0f; }},
    {"rho_terminated", rl::MetricKind::kRate,
     [](const EpisodeInputs& in) { return in.rho_violated ? 1.0f : 0.0f; }},
    {"unstable", rl::MetricKind::kRate,
     [](const EpisodeInputs& in) { return in.unstable ? 1.0f : 0.0f; }},
}};

// Why an episode ended (rl::StepBatch::end_cause), for `ogmp eval`'s "episodes ended by" table.
// Where several hold in one step the first in this order is named; the rho bounds name their
// axis (the base's x, y, z, then the object's x, y in detach), the first axis outside.
enum EndCause : int {
  kEndTimeLimit,
  kEndUnstable,  // the physics engine reset a world that blew up
  kEndFall,
  // A rho bound, per axis and side: "+" the state was beyond the reference + rho on that world
  // axis, "-" short of the reference - rho (soccer-kick runs along +x: x+ is ahead of it).
  kEndRhoBaseXPlus,
  kEndRhoBaseXMinus,
  kEndRhoBaseYPlus,
  kEndRhoBaseYMinus,
  kEndRhoBaseZPlus,
  kEndRhoBaseZMinus,
  kEndRhoObjectXPlus,
  kEndRhoObjectXMinus,
  kEndRhoObjectYPlus,
  kEndRhoObjectYMinus,
  kEndLeftMode,    // a single mode's episode that dropped to a lower rank (multi-policy baseline)
  kEndHandedOver,  // a single mode's episode handed over to a higher rank (its success)
};
inline constexpr std::array<std::string_view, 15> kEndCauseNames{
    "time limit",    "unstable physics", "fall",          "rho base x+",   "rho base x-",
    "rho base y+",   "rho base y-",      "rho base z+",   "rho base z-",   "rho object x+",
    "rho object x-", "rho object y+",    "rho object y-", "left its mode", "handed over"};

// The end cause of a rho bound left on `axis` (0-2 base x/y/z, 3-4 object x/y), on the side of
// the reference the state was on.
inline int rho_end_cause(int axis, bool beyond_reference) {
  return kEndRhoBaseXPlus + 2 * axis + (beyond_reference ? 0 : 1);
}

}  // namespace ogmp::tasks::loco_manipulation
