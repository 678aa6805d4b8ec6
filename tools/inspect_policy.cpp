#include "tools/inspect_policy.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/run_config.hpp"
#include "common/error.hpp"
#include "engine/robot_model.hpp"
#include "rl/checkpoint.hpp"
#include "rl/gaussian.hpp"
#include "rl/memory.hpp"
#include "rl/policy.hpp"

namespace ogmp::tools {
namespace {

// The names of the policy's actions: the robot's actuated joints in action order where the
// checkpoint's run had a robot with as many joints as actions, else "action k"; and those
// joints' PD stiffness (empty without a robot).
std::vector<std::string> action_names(const rl::Checkpoint& ck, int n, const std::string& origin,
                                      std::string& task, std::string& robot,
                                      std::vector<double>& kp) {
  std::vector<std::string> names;
  if (ck.has("config")) {
    const Config config = app::load_stored_config(ck.get("config"), origin);
    task = config.has("task") ? config.string("task") : "";
    if (config.has("robot")) {
      robot = config.string("robot");
      const std::string profile =
          config.has("env.actuators") ? config.string("env.actuators") : "default";
      // The robot file as it is now: if it no longer loads, or has other joints, the actions
      // keep their numbers (the checkpoint itself stays readable).
      try {
        const auto model = engine::load_robot(robot, profile);
        if (model->num_joints() == n) {
          names = model->joint_names;
          for (const engine::JointActuator& a : model->actuators) kp.push_back(a.kp);
        }
      } catch (const Error& e) {
        std::fprintf(stderr, "warning: %s: the actions are numbered, not named\n", e.what());
      }
    }
  }
  if (names.empty())
    for (int k = 0; k < n; ++k) names.push_back("action " + std::to_string(k));
  return names;
}

}  // namespace

nlohmann::json policy_summary(const std::filesystem::path& checkpoint) {
  const rl::Checkpoint ck = rl::Checkpoint::read(checkpoint);  // read once, for all of it
  const rl::Policy policy(ck);
  const rl::ActorCriticSpec& s = policy.spec();
  nlohmann::json j;
  j["checkpoint"] = checkpoint.string();
  std::string task, robot;
  std::vector<double> kp;
  const std::vector<std::string> names =
      action_names(ck, s.action_dim, checkpoint.string() + " (stored config)", task, robot, kp);
  j["task"] = task;
  j["robot"] = robot;
  // Training state, where the checkpoint is a training one (rl/runner.cpp writes these).
  if (ck.has("counters")) {
    Eigen::Matrix<long long, 3, 1> counters;
    ck.get_array("counters", counters);
    j["iteration"] = counters[2];
  }
  if (ck.has("env_steps")) {
    Eigen::Matrix<long long, 1, 1> steps;
    ck.get_array("env_steps", steps);
    j["env_steps"] = steps[0];
  }
  if (ck.has("learning_rate")) {
    Eigen::Matrix<float, 1, 1> lr;
    ck.get_array("learning_rate", lr);
    j["learning_rate"] = lr[0];
  }
  j["network"] = {{"obs_dim", s.obs_dim},
                  {"action_dim", s.action_dim},
                  {"memory", rl::memory_kind_name(s.memory)},
                  {"memory_hidden", s.memory_hidden},
                  {"actor_hidden", s.actor_hidden},
                  {"critic_hidden", s.critic_hidden},
                  {"init_noise_std", s.init_noise_std}};
  const Eigen::VectorXf log_std = policy.log_std();
  nlohmann::json actions = nlohmann::json::array();
  for (int k = 0; k < s.action_dim; ++k) {
    nlohmann::json a = {{"name", names[size_t(k)]}, {"std", std::exp(log_std[k])}};
    if (!kp.empty()) a["kp"] = kp[size_t(k)];  // a joint target's reach into the torque
    actions.push_back(a);
  }
  j["action_std"] = actions;
  j["entropy"] = rl::gaussian_entropy(log_std);  // nats, as training's `entropy` column
  return j;
}

void print_policy_summary(const nlohmann::json& j) {
  std::printf("%s\n", j["checkpoint"].get<std::string>().c_str());
  const std::string task = j["task"], robot = j["robot"];
  if (!task.empty())
    std::printf("  task '%s'%s\n", task.c_str(),
                robot.empty() ? "" : (", robot '" + robot + "'").c_str());
  if (j.contains("iteration"))
    std::printf("  iteration %lld, %.1f M env steps, learning rate %.3g\n",
                j["iteration"].get<long long>(), double(j.value("env_steps", 0LL)) / 1e6,
                j.value("learning_rate", 0.0));
  const nlohmann::json& n = j["network"];
  std::string shape = std::to_string(n["obs_dim"].get<int>()) + " observations -> ";
  if (n["memory"] != "none")
    shape += n["memory"].get<std::string>() + " " + std::to_string(n["memory_hidden"].get<int>()) +
             " -> ";
  shape += "MLP [";
  for (size_t k = 0; k < n["actor_hidden"].size(); ++k)
    shape += (k ? ", " : "") + std::to_string(n["actor_hidden"][k].get<int>());
  shape += "] -> " + std::to_string(n["action_dim"].get<int>()) + " actions";
  std::printf("  actor: %s\n", shape.c_str());
  std::printf(
      "\n  action std (training samples around the mean; %.3g at iteration 0), entropy "
      "%.3f nats\n",
      n["init_noise_std"].get<double>(), j["entropy"].get<double>());
  const bool gains = !j["action_std"].empty() && j["action_std"][0].contains("kp");
  if (gains) std::printf("    %-28s %7s %9s\n", "joint", "std", "PD kp");
  for (const auto& a : j["action_std"]) {
    std::printf("    %-28s %7.4f", a["name"].get<std::string>().c_str(), a["std"].get<double>());
    if (gains) std::printf(" %9.2f", a["kp"].get<double>());
    std::printf("\n");
  }
}

}  // namespace ogmp::tools
