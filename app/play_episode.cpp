#include "app/play_episode.hpp"

#include "common/error.hpp"
#include "rl/policy.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::app {

PlayedEpisode play_episode(const std::string& checkpoint, long long seed) {
  rl::Policy policy(checkpoint);
  if (policy.config_toml().empty())
    throw Error("checkpoint '" + checkpoint + "' holds no run configuration");
  const Config stored = Config::from_string(policy.config_toml(), checkpoint + " (stored config)");
  Config config = tasks::load_task_config(stored.string("task"));
  config.overlay_string(policy.config_toml(), checkpoint + " (stored config)");
  auto env = tasks::make_env(config, 1);
  const rl::EnvSpec& spec = env->spec();
  env->set_evaluation(true);
  env->reset(static_cast<uint64_t>(seed));
  policy.reset_all();

  nlohmann::json frames = nlohmann::json::array();
  Eigen::MatrixXf actions;
  double ret = 0;
  int steps = 0;
  for (; steps <= spec.max_episode_steps; ++steps) {
    policy.act(env->batch().obs, actions);
    env->step(actions);
    const rl::StepBatch& b = env->batch();
    ret += b.reward[0];
    std::vector<float> row(b.trace.col(0).data(), b.trace.col(0).data() + b.trace.rows());
    frames.push_back({{"t", (steps + 1) * spec.control_dt},
                      {"mode_from", b.mode_from[0]},
                      {"mode_to", b.mode_to[0]},
                      {"state", row}});
    if (b.terminated[0] || b.truncated[0]) break;
  }
  const rl::StepBatch& b = env->batch();
  nlohmann::json metrics = nlohmann::json::object();
  for (size_t k = 0; k < spec.episode_metrics.size(); ++k)
    metrics[spec.episode_metrics[k]] = b.episode_metrics(static_cast<Eigen::Index>(k), 0);

  PlayedEpisode p;
  p.task = config.string("task");
  p.steps = steps + 1;
  p.seconds = (steps + 1) * spec.control_dt;
  p.ret = ret;
  p.terminated = b.terminated[0];
  nlohmann::json& j = p.record;
  j["task"] = p.task;
  if (config.has("robot")) j["robot"] = config.string("robot");
  j["checkpoint"] = checkpoint;
  j["seed"] = seed;
  j["dt"] = spec.control_dt;
  j["modes"] = spec.mode_names;
  j["state_names"] = spec.trace_names;
  j["frames"] = frames;
  j["episode_metrics"] = metrics;
  j["return"] = ret;
  return p;
}

}  // namespace ogmp::app
