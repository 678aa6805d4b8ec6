#include "tasks/task_factory.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "tasks/reach_avoid/reach_avoid_env.hpp"
#ifdef OGMP_HAVE_ENGINE
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#endif

namespace ogmp::tasks {

std::vector<std::string> known_tasks() {
#ifdef OGMP_HAVE_ENGINE
  return {"reach-avoid", "soccer-kick", "soccer-stop", "move-box", "move-box-slope"};
#else
  return {"reach-avoid"};
#endif
}

std::filesystem::path task_defaults_path(const std::string& task) {
  std::string list;
  for (const auto& t : known_tasks()) {
    if (t == task) return asset_dir() / "tasks" / (task + ".toml");
    list += (list.empty() ? "" : ", ") + t;
  }
  throw Error("unknown task '" + task + "' (known tasks: " + list + ")");
}

Config load_task_config(const std::string& task) {
  return Config::from_file(task_defaults_path(task));
}

std::unique_ptr<rl::VecEnv> make_env(const Config& config, int num_envs, int first_env) {
  const std::string task = config.string("task");
  (void)task_defaults_path(task);  // validates the name
  if (task == "reach-avoid") {
    ReachAvoidSettings s = ReachAvoidSettings::from_config(config);
    if (num_envs > 0) s.num_envs = num_envs;
    s.first_env = first_env;
    return std::make_unique<ReachAvoidEnv>(s);
  }
#ifdef OGMP_HAVE_ENGINE
  if (is_loco_manipulation_task(task)) {
    LocoManipulationSettings s = LocoManipulationSettings::from_config(config);
    if (num_envs > 0) s.num_envs = num_envs;
    s.first_env = first_env;
    return std::make_unique<LocoManipulationEnv>(s);
  }
#endif
  throw Error("task '" + task + "' has no environment builder");
}

#ifdef OGMP_HAVE_ENGINE
std::unique_ptr<rl::VecEnv> make_env(const Config& config,
                                     const engine::PhysicsPoolFactory& physics, int num_envs,
                                     int first_env) {
  if (!physics) return make_env(config, num_envs, first_env);
  const std::string task = config.string("task");
  (void)task_defaults_path(task);
  if (!is_loco_manipulation_task(task))
    throw Error("task '" + task +
                "' steps no physics engine: another engine's physics applies "
                "to the loco-manipulation tasks only");
  LocoManipulationSettings s = LocoManipulationSettings::from_config(config);
  if (num_envs > 0) s.num_envs = num_envs;
  s.first_env = first_env;
  return std::make_unique<LocoManipulationEnv>(s, physics);
}
#endif

}  // namespace ogmp::tasks
