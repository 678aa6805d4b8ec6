#include "oracle/reach_manipulate_detach.hpp"

#include <cmath>

namespace ogmp::oracle {

using Rmd = ReachManipulateDetachOracle;

ModeGraph reach_manipulate_detach_modes(const RmdParams& p) {
  ModeGraph g({"reach", "manipulate", "detach"}, {p.ranks[0], p.ranks[1], p.ranks[2]});
  g.permit(Rmd::kReach, Rmd::kManipulate);
  g.permit(Rmd::kReach, Rmd::kDetach);
  g.permit(Rmd::kManipulate, Rmd::kReach);
  g.permit(Rmd::kManipulate, Rmd::kDetach);
  g.permit(Rmd::kDetach, Rmd::kManipulate);  // no detach -> reach: a kicked ball flies off
  return g;
}

Rmd::ReachManipulateDetachOracle(const RmdParams& params, int num_envs)
    : params_(params),
      automaton_(reach_manipulate_detach_modes(params), params.horizon_steps, num_envs),
      window_(kRefDim, params.horizon_steps, num_envs),
      region_(ModeArray::Zero(num_envs)) {}

void Rmd::distances(const RmdFeedback& fb, Eigen::ArrayXf& reach, Eigen::ArrayXf& detach) const {
  const auto robot = fb.robot_pos.topRows<2>();
  const auto object = fb.object_pos.topRows<2>();
  reach = (object - robot).colwise().norm().transpose().array();
  if (params_.variant == DetachVariant::kBox) {
    detach = (object - fb.target).colwise().norm().transpose().array();
  } else {
    detach = (robot - fb.target).colwise().norm().transpose().array();
  }
}

void Rmd::region(const RmdFeedback& fb, ModeArray& out) const {
  Eigen::ArrayXf reach, detach;
  distances(fb, reach, detach);
  out = (reach > params_.reach_threshold)
            .select(ModeArray::Constant(reach.size(), kReach),
                    (detach > params_.detach_threshold)
                        .select(ModeArray::Constant(reach.size(), kManipulate),
                                ModeArray::Constant(reach.size(), kDetach)));
}

void Rmd::plan(const Mask& envs, const RmdFeedback& fb) {
  const int n = automaton_.num_envs();
  const float dt = params_.horizon_s / static_cast<float>(params_.horizon_steps);
  const ModeArray& mode = automaton_.mode();
  Eigen::Matrix<float, kRefDim, 1> sample;
  for (int e = 0; e < n; ++e) {
    if (!envs[e]) continue;
    const Eigen::Vector2f robot = fb.robot_pos.col(e).head<2>();
    const Eigen::Vector2f object = fb.object_pos.col(e).head<2>();
    const Eigen::Vector2f target = fb.target.col(e);
    const Eigen::Vector2f heading(std::cos(fb.heading[e]), std::sin(fb.heading[e]));

    Eigen::Vector2f base_start = robot, base_vel = Eigen::Vector2f::Zero();
    Eigen::Vector2f object_start = object, object_vel = Eigen::Vector2f::Zero();
    float yaw = fb.heading[e];
    float object_z = fb.object_pos(2, e);
    if (mode[e] == kReach || mode[e] == kManipulate) {
      // Head for the object (reach) or the target (manipulate) at the reference speed.
      const Eigen::Vector2f to = (mode[e] == kReach ? object : target) - robot;
      const Eigen::Vector2f dir = to.norm() > 1e-6f ? Eigen::Vector2f(to.normalized()) : heading;
      yaw = std::atan2(dir.y(), dir.x());
      base_vel = params_.speed * dir;
    } else {
      object_z = params_.object_height;
      switch (params_.variant) {
        case DetachVariant::kKick:
          base_start = target;
          object_vel = params_.kick_speed * heading;
          break;
        case DetachVariant::kStop:
          base_start = target;
          break;
        case DetachVariant::kBox:
          yaw = fb.robot_yaw[e];  // the box env leaves the yaw free
          object_start = target;
          break;
      }
    }
    sample.setZero();
    sample(kBaseQuat) = std::cos(0.5f * yaw);
    sample(kBaseQuat + 3) = std::sin(0.5f * yaw);
    sample(kBasePos + 2) = params_.nominal_height;
    sample.segment<2>(kBaseLinVel) = base_vel;
    sample(kObjectPos + 2) = object_z;
    sample.segment<2>(kObjectVel) = object_vel;
    for (int k = 0; k <= params_.horizon_steps; ++k) {
      const float t = dt * static_cast<float>(k);
      sample.segment<2>(kBasePos) = base_start + t * base_vel;
      sample.segment<2>(kObjectPos) = object_start + t * object_vel;
      window_.at(e, k) = sample;
    }
  }
}

void Rmd::begin(const Mask& envs, const RmdFeedback& fb) {
  region(fb, region_);
  automaton_.begin(envs, region_);
  plan(envs, fb);
}

void Rmd::update(const RmdFeedback& fb) {
  region(fb, region_);
  automaton_.transition(region_);
  plan(automaton_.replan(), fb);
  automaton_.finish_replan();
}

const Eigen::MatrixXf& Rmd::current_reference() {
  window_.gather(automaton_.phase(), current_);
  return current_;
}

}  // namespace ogmp::oracle
