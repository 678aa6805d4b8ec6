#include "app/physics_choice.hpp"

#include "common/error.hpp"
#include "tasks/task_factory.hpp"
#ifdef OGMP_HAVE_MUJOCO_PHYSICS
#include "engine_mujoco/mujoco_pool.hpp"
#endif

namespace ogmp::app {

std::vector<std::string> known_physics() {
#ifdef OGMP_HAVE_MUJOCO_PHYSICS
  return {"bullet", "mujoco"};
#else
  return {"bullet"};
#endif
}

void check_physics(const std::string& physics) {
  for (const std::string& p : known_physics()) {
    if (p == physics) return;
  }
  if (physics == "mujoco") {
    throw Error(
        "--physics mujoco: this ogmp was built without MuJoCo (install libmujoco-dev, e.g. with "
        "tools/bootstrap.sh, and build again)");
  }
  std::string list;
  for (const std::string& p : known_physics()) list += (list.empty() ? "" : ", ") + p;
  throw Error("--physics: unknown engine '" + physics + "' (known: " + list + ")");
}

std::string physics_description(const std::string& physics) {
  check_physics(physics);
#ifdef OGMP_HAVE_MUJOCO_PHYSICS
  if (physics == "mujoco") return "MuJoCo " + engine_mujoco::MujocoPool::version();
#endif
  return "Bullet";
}

std::unique_ptr<rl::VecEnv> make_env_on(const Config& config, const std::string& physics,
                                        int num_envs) {
  check_physics(physics);
#ifdef OGMP_HAVE_MUJOCO_PHYSICS
  if (physics == "mujoco")
    return tasks::make_env(config, engine_mujoco::mujoco_pool_factory(), num_envs);
#endif
  return tasks::make_env(config, num_envs);
}

}  // namespace ogmp::app
