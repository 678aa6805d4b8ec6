#pragma once
// The reach-avoid task (paper §III) as tables: its reward terms, observation segments and
// episode metrics, each named once here (tasks/term_table.hpp).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string_view>

#include "tasks/phase_clock.hpp"
#include "tasks/term_table.hpp"

namespace ogmp::tasks::reach_avoid {

// One env's step, as the reward terms see it.
struct StepInputs {
  float position_error;  // |p - p_ref| (m)
  float velocity_error;  // |v - v_ref| (m/s)
  float position_scale, velocity_scale;
  float preference;  // the oracle's preference term, -1 or 0
  bool terminated;   // by a collision or the rho bound
};

// Reward terms: reference tracking as exp kernels, the preference, a penalty on failure.
inline constexpr std::array<RewardTerm<StepInputs>, 4> kRewardTerms{{
    {"tracking_position", "reward.position_weight",
     [](const StepInputs& in) { return std::exp(-in.position_scale * in.position_error); }},
    {"tracking_velocity", "reward.velocity_weight",
     [](const StepInputs& in) { return std::exp(-in.velocity_scale * in.velocity_error); }},
    {"preference", "reward.preference_weight", [](const StepInputs& in) { return in.preference; },
     false, 0.0},
    {"termination", "reward.termination_weight",
     [](const StepInputs& in) { return in.terminated ? -1.0f : 0.0f; }, false, 0.0},
}};

// The whole batch, as the observation segments see it (2 x N each).
struct ObservationInputs {
  const Eigen::MatrixXf &position, &velocity, &obstacle, &goal;
  const Eigen::ArrayXi& phase;
  int horizon_steps;
};

inline constexpr std::array<ObservationSegment<ObservationInputs>, 5> kObservationSegments{{
    {"position", entries(2),
     [](const ObservationInputs& in, int e, ObservationSlice o) { o = in.position.col(e); }},
    {"velocity", entries(2),
     [](const ObservationInputs& in, int e, ObservationSlice o) { o = in.velocity.col(e); }},
    {"obstacle_relative", entries(2),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = in.obstacle.col(e) - in.position.col(e);
     }},
    {"goal_relative", entries(2),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       o = in.goal.col(e) - in.position.col(e);
     }},
    {"phase", entries(2),
     [](const ObservationInputs& in, int e, ObservationSlice o) {
       write_phase(in.phase[e], in.horizon_steps, o);
     }},
}};

// A finished episode, as the metrics see it.
struct EpisodeInputs {
  bool reached_goal;  // came within the goal radius at some step
  bool collided;      // ended by touching the obstacle
  bool rho_violated;  // ended by the rho bound
};

inline constexpr std::array<EpisodeMetric<EpisodeInputs>, 4> kEpisodeMetrics{{
    {"success", rl::MetricKind::kSuccess,
     [](const EpisodeInputs& in) { return in.reached_goal && !in.collided ? 1.0f : 0.0f; }},
    {"collision", rl::MetricKind::kRate,
     [](const EpisodeInputs& in) { return in.collided ? 1.0f : 0.0f; }},
    {"goal_reached", rl::MetricKind::kRate,
     [](const EpisodeInputs& in) { return in.reached_goal ? 1.0f : 0.0f; }},
    {"rho_terminated", rl::MetricKind::kRate,
     [](const EpisodeInputs& in) { return in.rho_violated ? 1.0f : 0.0f; }},
}};

// Why an episode ended (rl::StepBatch::end_cause); a collision is named before the rho bound.
enum EndCause : int { kEndTimeLimit, kEndCollision, kEndRhoX, kEndRhoY };
inline constexpr std::array<std::string_view, 4> kEndCauseNames{"time limit", "collision", "rho x",
                                                                "rho y"};

}  // namespace ogmp::tasks::reach_avoid
