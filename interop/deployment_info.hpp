#pragma once
// What deployment code needs beside an exported policy (docs/interop.md, "The sidecar"): how to
// build the observation, what the actions mean, and the actuators the policy was trained with.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ogmp::interop {

struct DeploymentInfo {
  std::string task, robot;  // robot empty for tasks without one (reach-avoid)
  std::string memory;       // "none" | "lstm" | "gru"
  int memory_hidden = 0;
  int obs_dim = 0, action_dim = 0;
  std::vector<std::string> obs_names;  // one per observation entry, in order
  // Actions: joint position targets q* = action_scale * a + action_offset, per joint in action
  // order.
  std::vector<std::string> joint_names;
  std::vector<double> default_joint_pos, action_offset;
  double action_scale = 0;  // set by run_deployment from the run's config (no default here)
  double target_clamp = 0;  // |q*| limit the simulator applies (rad), 0 = none
  std::vector<double> kp, kd, effort_limit;
  double control_dt = 0, physics_dt = 0;
  int decimation = 0;
};

nlohmann::json deployment_json(const DeploymentInfo& info);

}  // namespace ogmp::interop
