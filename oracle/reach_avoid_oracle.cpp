#include "oracle/reach_avoid_oracle.hpp"

#include <cmath>

namespace ogmp::oracle {

ModeGraph reach_avoid_modes(const ReachAvoidParams& params) {
  ModeGraph g({"reach", "avoid"}, {params.reach_rank, params.avoid_rank});
  g.permit(ReachAvoidOracle::kReach, ReachAvoidOracle::kAvoid);
  g.permit(ReachAvoidOracle::kAvoid, ReachAvoidOracle::kReach);
  return g;
}

ReachAvoidOracle::ReachAvoidOracle(const ReachAvoidParams& params, int num_envs)
    : params_(params),
      automaton_(reach_avoid_modes(params), params.horizon_steps, num_envs),
      window_(kRefDim, params.horizon_steps, num_envs),
      region_(ModeArray::Zero(num_envs)) {}

void ReachAvoidOracle::region(const ReachAvoidFeedback& fb, ModeArray& out) const {
  const Eigen::Index n = fb.robot.cols();
  out.resize(n);
  const Eigen::ArrayXf dist = (fb.robot - fb.obstacle).colwise().norm().transpose().array();
  for (Eigen::Index e = 0; e < n; ++e) out[e] = dist[e] >= params_.avoid_distance ? kReach : kAvoid;
}

namespace {

// Rotates v by angle (radians, counter-clockwise).
Eigen::Vector2f rotate(const Eigen::Vector2f& v, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

float cross(const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

void ReachAvoidOracle::velocity_field(int mode, const Eigen::MatrixXf& q,
                                      const ReachAvoidFeedback& fb, Eigen::MatrixXf& out) const {
  const Eigen::Index n = q.cols();
  out.resize(2, n);
  for (Eigen::Index e = 0; e < n; ++e) {
    const Eigen::Vector2f to_goal = fb.goal.col(e) - q.col(e);
    const float goal_dist = to_goal.norm();
    const Eigen::Vector2f g =
        goal_dist > 1e-6f ? Eigen::Vector2f(to_goal / goal_dist) : Eigen::Vector2f::Zero();
    const Eigen::Vector2f to_obstacle = fb.obstacle.col(e) - q.col(e);
    const float obstacle_dist = to_obstacle.norm();
    const Eigen::Vector2f u = obstacle_dist > 1e-6f ? Eigen::Vector2f(to_obstacle / obstacle_dist)
                                                    : Eigen::Vector2f(-1.0f, 0.0f);
    // Pass the obstacle on the side it leaves free (the goal line's other side).
    const float side = cross(g, u) >= 0.0f ? 1.0f : -1.0f;
    // Speed: constant, slowing linearly to rest inside the slow radius around the goal.
    const float speed = params_.speed * std::min(1.0f, goal_dist / params_.goal_slow_radius);

    if (mode == kReach) {
      out.col(e) = speed * g;
      continue;
    }
    // Avoid: head for the goal if it lies away from the obstacle, else along the tangent,
    // tilted outward.
    if (g.dot(u) <= 0.0f) {
      out.col(e) = speed * g;
      continue;
    }
    const Eigen::Vector2f tangent = rotate(u, -side * 0.5f * static_cast<float>(M_PI));
    out.col(e) = params_.speed * (tangent - params_.avoid_outward * u).normalized();
  }
}

void ReachAvoidOracle::plan(const Mask& envs, const ReachAvoidFeedback& fb) {
  // Integrate every env's field (cheap) and keep the windows of the selected ones.
  const float h = params_.horizon_s / static_cast<float>(params_.horizon_steps);
  const Eigen::Index n = fb.robot.cols();
  const ModeArray& mode = automaton_.mode();
  q_ = fb.robot;
  Eigen::MatrixXf reach_v, avoid_v;
  for (int k = 0; k <= params_.horizon_steps; ++k) {
    velocity_field(kReach, q_, fb, reach_v);
    velocity_field(kAvoid, q_, fb, avoid_v);
    for (Eigen::Index e = 0; e < n; ++e) {
      if (!envs[e]) continue;
      const auto v = mode[e] == kReach ? reach_v.col(e) : avoid_v.col(e);
      auto ref = window_.at(static_cast<int>(e), k);
      ref.head<2>() = q_.col(e);
      ref.tail<2>() = v;
      q_.col(e) += h * v;
    }
  }
}

void ReachAvoidOracle::begin(const Mask& envs, const ReachAvoidFeedback& fb) {
  region(fb, region_);
  automaton_.begin(envs, region_);
  plan(envs, fb);
}

void ReachAvoidOracle::update(const ReachAvoidFeedback& fb) {
  region(fb, region_);
  automaton_.transition(region_);
  plan(automaton_.replan(), fb);
  automaton_.finish_replan();
}

const Eigen::MatrixXf& ReachAvoidOracle::current_reference() {
  window_.gather(automaton_.phase(), current_);
  return current_;
}

}  // namespace ogmp::oracle
