#include "tasks/reach_avoid/reach_avoid_env.hpp"

#include <cmath>

#include "common/bytes.hpp"
#include "common/error.hpp"
#include "common/rng_states.hpp"
#include "oracle/rho_bound.hpp"
#include "tasks/env_state_columns.hpp"
#include "tasks/episode_start.hpp"

namespace ogmp::tasks {
namespace {

constexpr int kChunk = 256;
constexpr int kMaxRank = 1000;  // ranks only order modes; a bound keeps them far from int's ends

}  // namespace

ReachAvoidSettings ReachAvoidSettings::from_config(const Config& c) {
  ReachAvoidSettings s;
  s.num_envs = static_cast<int>(c.integer("env.num_envs", 1, 1 << 20));
  s.control_dt = static_cast<float>(c.real("env.control_dt", 1e-4, 10.0));
  // An hour: far above any task, far below the int step counts it becomes.
  const double episode_s = c.real("env.episode_length_s", s.control_dt, 3600.0);
  s.max_episode_steps = static_cast<int>(std::lround(episode_s / s.control_dt));
  s.max_accel = static_cast<float>(c.real("env.max_accel", 1e-6, 1e3));
  const auto goal = c.reals("env.goal_distance");
  const auto frac = c.reals("env.obstacle_fraction");
  if (goal.size() != 2 || !(goal[0] > 0) || goal[1] < goal[0] || goal[1] > 1e3) {
    throw Error("config key 'env.goal_distance' (from " + c.origin("env.goal_distance") +
                ") must be [min, max] with 0 < min <= max <= 1000");
  }
  if (frac.size() != 2 || frac[0] < 0 || frac[1] > 1 || frac[1] < frac[0]) {
    throw Error("config key 'env.obstacle_fraction' (from " + c.origin("env.obstacle_fraction") +
                ") must be [min, max] within [0, 1]");
  }
  s.goal_distance_min = static_cast<float>(goal[0]);
  s.goal_distance_max = static_cast<float>(goal[1]);
  s.obstacle_fraction_min = static_cast<float>(frac[0]);
  s.obstacle_fraction_max = static_cast<float>(frac[1]);
  s.obstacle_lateral_std = static_cast<float>(c.real("env.obstacle_lateral_std", 0.0, 1e3));
  s.start_position_std = static_cast<float>(c.real("env.start_position_std", 0.0, 1e3));
  s.collision_radius = static_cast<float>(c.real("env.collision_radius", 0.0, 1e3));
  s.goal_radius = static_cast<float>(c.real("env.goal_radius", 1e-6, 1e3));
  s.random_initial_episode_length = c.boolean("env.random_initial_episode_length");

  s.oracle.speed = static_cast<float>(c.real("oracle.speed", 1e-6, 1e3));
  s.oracle.avoid_distance = static_cast<float>(c.real("oracle.avoid_distance", 0.0, 1e3));
  s.oracle.goal_slow_radius = static_cast<float>(c.real("oracle.goal_slow_radius", 1e-6, 1e3));
  s.oracle.avoid_outward = static_cast<float>(c.real("oracle.avoid_outward", 0.0, 1e3));
  s.oracle.horizon_s = static_cast<float>(c.real("oracle.horizon_s", 1e-3, 3600.0));
  s.oracle.horizon_steps = static_cast<int>(c.integer("oracle.horizon_steps", 1, 10000));
  s.oracle.reach_rank = static_cast<int>(c.integer("oracle.reach_rank", 0, kMaxRank));
  s.oracle.avoid_rank = static_cast<int>(c.integer("oracle.avoid_rank", 0, kMaxRank));

  s.weights = read_weights(c, reach_avoid::kRewardTerms);
  s.position_scale = static_cast<float>(c.real("reward.position_scale", 0.0, 1e6));
  s.velocity_scale = static_cast<float>(c.real("reward.velocity_scale", 0.0, 1e6));

  const auto rho = c.reals("termination.rho");
  if (rho.size() != 2 || !(rho[0] > 0) || !(rho[1] > 0) || rho[0] > 1e3 || rho[1] > 1e3) {
    throw Error("config key 'termination.rho' (from " + c.origin("termination.rho") +
                ") must be two positive bounds [x, y], at most 1000");
  }
  s.rho = Eigen::Vector2f(static_cast<float>(rho[0]), static_cast<float>(rho[1]));
  s.eval_rho_terminations = c.boolean("eval.rho_terminations");
  return s;
}

ReachAvoidEnv::ReachAvoidEnv(const ReachAvoidSettings& s)
    : s_(s),
      oracle_(s.oracle, s.num_envs),
      driver_("reach-avoid", s.num_envs, kActionDim, s.max_episode_steps, kChunk) {
  const int n = s.num_envs;
  spec_.num_envs = n;
  spec_.action_dim = kActionDim;
  spec_.max_episode_steps = s.max_episode_steps;
  spec_.control_dt = s.control_dt;
  describe_tables(spec_, reach_avoid::kRewardTerms, reach_avoid::kObservationSegments,
                  reach_avoid::kEpisodeMetrics, 0);
  spec_.mode_names = oracle_.automaton().graph().names();
  spec_.trace_names = {"robot_x", "robot_y", "obstacle_x", "obstacle_y", "goal_x", "goal_y"};
  spec_.obs_names = {"robot_x",
                     "robot_y",
                     "robot_vx",
                     "robot_vy",
                     "obstacle_minus_robot_x",
                     "obstacle_minus_robot_y",
                     "goal_minus_robot_x",
                     "goal_minus_robot_y",
                     "phase_sin",
                     "phase_cos"};
  batch_.trace = Eigen::MatrixXf::Zero(6, n);
  batch_.end_cause = Eigen::ArrayXi::Zero(n);
  spec_.end_causes.assign(reach_avoid::kEndCauseNames.begin(), reach_avoid::kEndCauseNames.end());

  batch_.obs = Eigen::MatrixXf::Zero(spec_.obs_dim, n);
  batch_.reward = Eigen::VectorXf::Zero(n);
  batch_.reward_terms =
      Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(spec_.reward_terms.size()), n);
  batch_.terminated = rl::Mask::Zero(n);
  batch_.truncated = rl::Mask::Zero(n);
  batch_.mode_from = Eigen::ArrayXi::Zero(n);
  batch_.mode_to = Eigen::ArrayXi::Zero(n);
  batch_.episode_metrics =
      Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(spec_.episode_metrics.size()), n);
  pos_ = vel_ = obstacle_ = goal_ = Eigen::MatrixXf::Zero(2, n);
  reached_goal_ = collided_ = rho_violated_ = rl::Mask::Zero(n);
  rho_axis_ = Eigen::ArrayXi::Constant(n, -1);
  rng_.resize(static_cast<size_t>(n));
}

void ReachAvoidEnv::sample_scene(int e) {
  Rng& r = rng_[static_cast<size_t>(e)];
  const Eigen::Vector2f start(s_.start_position_std * r.normal(),
                              s_.start_position_std * r.normal());
  const float angle = static_cast<float>(r.uniform(-M_PI, M_PI));
  const float dist = static_cast<float>(r.uniform(s_.goal_distance_min, s_.goal_distance_max));
  const Eigen::Vector2f dir(std::cos(angle), std::sin(angle));
  const Eigen::Vector2f goal = start + dist * dir;
  const float frac =
      static_cast<float>(r.uniform(s_.obstacle_fraction_min, s_.obstacle_fraction_max));
  const Eigen::Vector2f lateral(-dir.y(), dir.x());
  const Eigen::Vector2f obstacle =
      start + frac * dist * dir + s_.obstacle_lateral_std * r.normal() * lateral;
  pos_.col(e) = start;
  vel_.col(e).setZero();
  obstacle_.col(e) = obstacle;
  goal_.col(e) = goal;
}

void ReachAvoidEnv::begin_episodes(const rl::Mask& envs) {
  for (int e = 0; e < spec_.num_envs; ++e) {
    if (!envs[e]) continue;
    sample_scene(e);
    driver_.episode_step[e] = 0;
    reached_goal_[e] = 0;
  }
  oracle_.begin(envs, {pos_, obstacle_, goal_});
}

void ReachAvoidEnv::place(int e, const Eigen::Vector2f& start, const Eigen::Vector2f& obstacle,
                          const Eigen::Vector2f& goal) {
  pos_.col(e) = start;
  vel_.col(e).setZero();
  obstacle_.col(e) = obstacle;
  goal_.col(e) = goal;
  driver_.episode_step[e] = 0;
  reached_goal_[e] = 0;
  rl::Mask one = rl::Mask::Zero(spec_.num_envs);
  one[e] = 1;
  oracle_.begin(one, {pos_, obstacle_, goal_});
  write_observations();
}

void ReachAvoidEnv::reset(uint64_t seed) {
  seed_reset_streams(seed, rng_, s_.first_env);
  begin_episodes(rl::Mask::Ones(spec_.num_envs));
  if (s_.random_initial_episode_length && !evaluation_) {
    spread_first_timeouts(rng_, driver_.episode_step, s_.max_episode_steps);
  }
  clear_step_outcome(batch_, oracle_.automaton().mode());
  write_observations();
}

void ReachAvoidEnv::simulate(const Eigen::MatrixXf& actions) {
  const float dt = s_.control_dt;
  // Exact double-integrator update under a constant, bounded acceleration.
  for_each_env(spec_.num_envs, kChunk, [&](int e) {
    const Eigen::Vector2f u = actions.col(e).cwiseMax(-1.0f).cwiseMin(1.0f) * s_.max_accel;
    pos_.col(e) += vel_.col(e) * dt + 0.5f * u * dt * dt;
    vel_.col(e) += u * dt;
  });
}

bool ReachAvoidEnv::kernel(int e, Eigen::MatrixXf::ConstColXpr ref, int /*mode*/,
                           float preference) {
  const bool collided = (pos_.col(e) - obstacle_.col(e)).norm() < s_.collision_radius;
  rho_axis_[e] = !evaluation_ || s_.eval_rho_terminations
                     ? oracle::first_rho_violation(pos_.col(e), ref.head<2>(), s_.rho)
                     : -1;
  const bool outside = rho_axis_[e] >= 0;
  if ((pos_.col(e) - goal_.col(e)).norm() < s_.goal_radius) reached_goal_[e] = 1;
  const bool terminated = collided || outside;
  collided_[e] = collided ? 1 : 0;
  rho_violated_[e] = outside ? 1 : 0;

  const reach_avoid::StepInputs in{(pos_.col(e) - ref.head<2>()).norm(),
                                   (vel_.col(e) - ref.tail<2>()).norm(),
                                   s_.position_scale,
                                   s_.velocity_scale,
                                   preference,
                                   terminated};
  auto terms = batch_.reward_terms.col(e);
  write_reward_terms<reach_avoid::kRewardTerms>(s_.weights, in, terms);
  batch_.reward[e] = terms.sum();

  auto trace = batch_.trace.col(e);
  trace.segment<2>(0) = pos_.col(e);
  trace.segment<2>(2) = obstacle_.col(e);
  trace.segment<2>(4) = goal_.col(e);
  return terminated;
}

void ReachAvoidEnv::end_episode(int e, Eigen::MatrixXf::ColXpr metrics) const {
  write_episode_metrics<reach_avoid::kEpisodeMetrics>(
      reach_avoid::EpisodeInputs{reached_goal_[e] != 0, collided_[e] != 0, rho_violated_[e] != 0},
      metrics);
}

int ReachAvoidEnv::end_cause(int e, const rl::StepBatch& /*batch*/) const {
  if (collided_[e] != 0) return reach_avoid::kEndCollision;
  if (rho_axis_[e] >= 0) return reach_avoid::kEndRhoX + rho_axis_[e];
  return reach_avoid::kEndTimeLimit;  // nothing else ends a reach-avoid episode
}

void ReachAvoidEnv::write_observations() {
  const reach_avoid::ObservationInputs in{
      pos_, vel_, obstacle_, goal_, oracle_.automaton().phase(), s_.oracle.horizon_steps};
  for_each_env(spec_.num_envs, kChunk, [&](int e) {
    write_observation<reach_avoid::kObservationSegments>(in, e, spec_.observation_segments,
                                                         batch_.obs.col(e));
  });
}

// save_state()'s layout by env: rng, pos, vel, obstacle, goal, episode step, reached goal, mode,
// phase, max rank, observation; each env's reference window; the evaluation flag.
const EnvStateColumns kStateColumns{{8, 4, 4, 4, 4, 4, 1, 4, 4, 4, 4}, 4, 1};

std::string ReachAvoidEnv::merge_states(const std::vector<std::string>& parts,
                                        const std::vector<int>& envs) const {
  return kStateColumns.merge(parts, envs, "reach-avoid env state");
}

std::string ReachAvoidEnv::slice_state(std::string_view whole, int total, int first,
                                       int count) const {
  return kStateColumns.slice(whole, total, first, count, "reach-avoid env state");
}

std::string ReachAvoidEnv::save_state() const {
  ByteWriter w;
  const auto& a = oracle_.automaton();
  w.array(pack_rngs(rng_))
      .array(pos_)
      .array(vel_)
      .array(obstacle_)
      .array(goal_)
      .array(driver_.episode_step)
      .array(reached_goal_);
  w.array(a.mode()).array(a.phase()).array(a.max_rank()).array(batch_.obs);
  // The reference windows, env by env.
  for (int e = 0; e < spec_.num_envs; ++e) w.array(oracle_.window().window(e));
  w.value(static_cast<uint8_t>(evaluation_));
  return std::move(w).str();
}

std::string ReachAvoidEnv::load_state(std::string_view bytes) {
  ByteReader r(bytes, "reach-avoid env state");
  RngStates rng(2 * static_cast<Eigen::Index>(rng_.size()));
  auto& a = oracle_.automaton();
  r.array(rng)
      .array(pos_)
      .array(vel_)
      .array(obstacle_)
      .array(goal_)
      .array(driver_.episode_step)
      .array(reached_goal_);
  r.array(a.mutable_mode()).array(a.mutable_phase()).array(a.mutable_max_rank()).array(batch_.obs);
  unpack_rngs(rng, rng_);
  const int samples = oracle_.window().samples();
  for (int e = 0; e < spec_.num_envs; ++e) {
    Eigen::MatrixXf win(oracle::ReachAvoidOracle::kRefDim, samples);
    r.array(win);
    for (int k = 0; k < samples; ++k) oracle_.mutable_window().at(e, k) = win.col(k);
  }
  uint8_t eval = 0;
  r.value(eval);
  evaluation_ = eval != 0;
  if (!r.done()) throw Error("reach-avoid env state: unexpected trailing bytes");
  return {};
}

}  // namespace ogmp::tasks
