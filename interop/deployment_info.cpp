#include "interop/deployment_info.hpp"

namespace ogmp::interop {

nlohmann::json deployment_json(const DeploymentInfo& d) {
  nlohmann::json j;
  j["format"] = "ogmp-policy-sidecar-1";
  j["task"] = d.task;
  j["robot"] = d.robot.empty() ? nlohmann::json() : nlohmann::json(d.robot);
  j["policy"] = {
      {"memory", d.memory},
      {"memory_hidden", d.memory_hidden},
      {"obs_dim", d.obs_dim},
      {"action_dim", d.action_dim},
      {"inputs", d.memory == "lstm"  ? std::vector<std::string>{"obs", "h_in", "c_in"}
                 : d.memory == "gru" ? std::vector<std::string>{"obs", "h_in"}
                                     : std::vector<std::string>{"obs"}},
      {"outputs", d.memory == "lstm"  ? std::vector<std::string>{"actions", "h_out", "c_out"}
                  : d.memory == "gru" ? std::vector<std::string>{"actions", "h_out"}
                                      : std::vector<std::string>{"actions"}},
      {"reset_memory_at_episode_start", d.memory != "none"}};
  j["observation"] = d.obs_names;
  j["control"] = {{"control_dt", d.control_dt},
                  {"control_hz", d.control_dt > 0 ? 1.0 / d.control_dt : 0.0},
                  {"physics_dt", d.physics_dt},
                  {"decimation", d.decimation}};
  nlohmann::json action;
  action["meaning"] = d.joint_names.empty()
                          ? "task-defined"
                          : "joint position targets: q* = action_scale * a + action_offset";
  action["joint_names"] = d.joint_names;
  action["action_scale"] = d.action_scale;
  action["action_offset"] = d.action_offset;
  action["default_joint_pos"] = d.default_joint_pos;
  action["target_clamp"] = d.target_clamp;
  j["action"] = action;
  j["actuators"] = {{"kind", "PD: tau = kp (q* - q) - kd qdot, clamped to effort_limit"},
                    {"kp", d.kp},
                    {"kd", d.kd},
                    {"effort_limit", d.effort_limit}};
  return j;
}

}  // namespace ogmp::interop
