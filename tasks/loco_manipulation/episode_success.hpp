#pragma once
// Success of a finished loco-manipulation episode (paper Table III: "the ball reaches the goal
// and the robot stands within the detached region"), decided from its final state. The episode
// must also have run to its time limit without falling (the caller checks that).
#include <Eigen/Core>

#include "oracle/reach_manipulate_detach.hpp"

namespace ogmp::tasks {

// From the task's [success] section and the oracle's detach threshold (no defaults here).
struct SuccessCriteria {
  float detach_threshold{};  // the detach region's radius around the target (m)
  float kick_distance{};     // kick: the ball ends at least this far past the target
  float stop_radius{};       // stop: the ball rests within this of the target...
  float stop_speed{};        // ...no faster than this (m/s)
};

// robot, object, target: xy in the world frame; heading: the task direction (unit vector).
inline bool episode_success(oracle::DetachVariant variant, const SuccessCriteria& c,
                            const Eigen::Vector2f& robot, const Eigen::Vector2f& object,
                            float object_speed, const Eigen::Vector2f& target,
                            const Eigen::Vector2f& heading) {
  const bool robot_at_target = (robot - target).norm() <= c.detach_threshold;
  switch (variant) {
    case oracle::DetachVariant::kKick:
      return robot_at_target && (object - target).dot(heading) >= c.kick_distance;
    case oracle::DetachVariant::kStop:
      return robot_at_target && (object - target).norm() <= c.stop_radius &&
             object_speed <= c.stop_speed;
    case oracle::DetachVariant::kBox:
      return (object - target).norm() <= c.detach_threshold;
  }
  return false;
}

}  // namespace ogmp::tasks
