#include "interop/run_deployment.hpp"

#include "common/error.hpp"
#include "interop/joint_order.hpp"
#include "interop/reordered_policy.hpp"
#ifdef OGMP_HAVE_ENGINE
#include "engine/robot_model.hpp"
#endif
#include "tasks/loco_manipulation/loco_manipulation_settings.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::interop {

DeploymentInfo run_deployment_info(const Config& config, const rl::ActorCriticSpec& policy) {
  DeploymentInfo d;
  d.task = config.string("task");
  d.memory = rl::memory_kind_name(policy.memory);
  d.memory_hidden = policy.memory == rl::MemoryKind::kNone ? 0 : policy.memory_hidden;
  d.obs_dim = policy.obs_dim;
  d.action_dim = policy.action_dim;
  const auto env = tasks::make_env(config, 1);
  const rl::EnvSpec& spec = env->spec();
  if (spec.obs_dim != policy.obs_dim || spec.action_dim != policy.action_dim) {
    throw Error("export: the policy has " + std::to_string(policy.obs_dim) + " observations and " +
                std::to_string(policy.action_dim) + " actions, but its run's task builds " +
                std::to_string(spec.obs_dim) + " and " + std::to_string(spec.action_dim));
  }
  d.obs_names = spec.obs_names;
  d.control_dt = spec.control_dt;
  // A task without physics substeps or action scaling (reach-avoid) steps once per action and
  // takes the action as it is. The loco-manipulation task's bounds
  // (tasks/loco_manipulation/loco_manipulation_settings.cpp): nothing is narrowed or truncated
  // on its way into the sidecar.
  d.physics_dt =
      config.has("env.physics_dt") ? config.real("env.physics_dt", 1e-5, 0.1) : spec.control_dt;
  d.decimation = config.has("env.decimation")
                     ? static_cast<int>(config.integer("env.decimation", 1, 1000))
                     : 1;
  d.action_scale =
      config.has("env.action_scale") ? config.real("env.action_scale", 1e-6, 1e30) : 1.0;
  if (!config.has("robot")) return d;
  d.robot = config.string("robot");
#ifdef OGMP_HAVE_ENGINE
  // The gains the policy was trained with: the run's actuator profile.
  const auto robot = engine::load_robot(
      d.robot, config.has("env.actuators") ? tasks::actuator_profile(config, d.robot) : "default");
  d.joint_names = robot->joint_names;
  const bool offset =
      config.has("env.action_offset_default") && config.boolean("env.action_offset_default");
  for (int j = 0; j < robot->num_joints(); ++j) {
    const double q0 = robot->default_joint_pos[j];
    const engine::JointActuator& a = robot->actuators[static_cast<size_t>(j)];
    d.default_joint_pos.push_back(q0);
    d.action_offset.push_back(offset ? q0 : 0.0);
    d.kp.push_back(a.kp);
    d.kd.push_back(a.kd);
    d.effort_limit.push_back(a.effort);
  }
  d.target_clamp = robot->action_clamp;
#endif
  return d;
}

std::unique_ptr<OnnxPolicy> load_onnx_policy_for(const std::filesystem::path& file,
                                                 const Config& config) {
  auto policy = std::make_unique<OnnxPolicy>(file);
  const auto env = tasks::make_env(config, 1);
  std::string what = "task " + config.string("task");
  if (config.has("robot")) what += " with robot " + config.string("robot");
  policy->check_fits(env->spec().obs_dim, env->spec().action_dim, what);
  return policy;
}

std::unique_ptr<rl::InferencePolicy> load_external_policy(const std::filesystem::path& file,
                                                          const Config& config,
                                                          const std::string& joint_order) {
  if (joint_order != "ours" && joint_order != "isaac_lab") {
    throw Error("--joint-order must be 'ours' or 'isaac_lab', got '" + joint_order + "'");
  }
  std::unique_ptr<rl::InferencePolicy> policy = load_onnx_policy_for(file, config);
  if (joint_order == "ours") return policy;
#ifdef OGMP_HAVE_ENGINE
  return in_isaac_lab_joint_order(std::move(policy), config);
#else
  throw Error("--joint-order isaac_lab needs the engine (a robot)");
#endif
}

}  // namespace ogmp::interop

#ifdef OGMP_HAVE_ENGINE
namespace ogmp::interop {

std::vector<std::string> breadth_first_joint_names(const std::string& robot_name) {
  const auto robot = engine::load_robot(robot_name);
  const engine::UrdfModel& urdf = robot->urdf;
  // bodies[j + 1] hangs on actuated joint j; its parent body's joint is the parent joint.
  std::vector<int> parent;
  for (int j = 0; j < urdf.dof(); ++j)
    parent.push_back(urdf.bodies[static_cast<size_t>(j + 1)].parent - 1);
  return breadth_first_order(robot->joint_names, parent);
}

std::unique_ptr<rl::InferencePolicy> in_isaac_lab_joint_order(
    std::unique_ptr<rl::InferencePolicy> policy, const Config& config) {
  if (!config.has("robot")) throw Error("--joint-order isaac_lab needs a task with a robot");
  const std::string robot = config.string("robot");
  const std::vector<std::string> ours = engine::load_robot(robot)->joint_names;
  const std::vector<std::string> isaac = breadth_first_joint_names(robot);
  const std::vector<int> action_rows =
      joint_permutation(isaac, ours, robot);  // ours[k] = isaac[action_rows[k]]
  // The policy's observation names: ours, with each per-joint block in Isaac Lab's order.
  const std::vector<std::string> env_names = tasks::make_env(config, 1)->spec().obs_names;
  std::vector<std::string> policy_names = env_names;
  for (const std::string prefix : {"q/", "qdot/"}) {
    size_t k = 0;
    for (std::string& name : policy_names) {
      if (name.starts_with(prefix)) name = prefix + isaac.at(k++);
    }
  }
  const std::vector<int> obs_rows =
      joint_permutation(env_names, policy_names, robot + " observations");
  return std::make_unique<ReorderedPolicy>(std::move(policy), obs_rows, action_rows);
}

}  // namespace ogmp::interop
#endif
