#pragma once
// The sidecar of a run's exported policy, taken from the run's configuration (task, action
// scaling, control rate), the task's observation layout and the robot model (joints, default
// pose, PD gains). The only part of interop/ that needs tasks/ and engine/.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "interop/deployment_info.hpp"
#include "interop/onnx_policy.hpp"
#include "rl/actor_critic.hpp"

namespace ogmp::interop {

DeploymentInfo run_deployment_info(const Config& config, const rl::ActorCriticSpec& policy);

// A robot's actuated joints in Isaac Lab's order (breadth-first over its tree); ours are
// depth-first (the robot model's joint_names).
std::vector<std::string> breadth_first_joint_names(const std::string& robot);

// An ONNX policy for the task and robot `config` describes; refuses one whose observation or
// action sizes do not match them, naming the file, the tensor, the task and the robot.
std::unique_ptr<OnnxPolicy> load_onnx_policy_for(const std::filesystem::path& file,
                                                 const Config& config);

// `policy`, trained with the robot's joints in Isaac Lab's order, run in ours: the "q/<joint>"
// and "qdot/<joint>" observation rows and the actions permuted by joint name.
std::unique_ptr<rl::InferencePolicy> in_isaac_lab_joint_order(
    std::unique_ptr<rl::InferencePolicy> policy, const Config& config);

// What `--policy FILE.onnx [--joint-order ours|isaac_lab]` runs: the checked ONNX policy,
// re-ordered where its joints are in Isaac Lab's order.
std::unique_ptr<rl::InferencePolicy> load_external_policy(const std::filesystem::path& file,
                                                          const Config& config,
                                                          const std::string& joint_order);

}  // namespace ogmp::interop
