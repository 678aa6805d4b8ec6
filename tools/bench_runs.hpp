#pragma once
// The measuring code of each `ogmp bench` verb, callable on its own: the verb (one file each)
// parses flags, calls run_*, prints with print_* and writes the JSON; `ogmp bench all` calls
// several in one process. Each run_* returns the JSON its verb writes with --json.
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace ogmp::tools {

// The 1-minute load average (/proc/loadavg), recorded beside every figure: on a shared 2-core
// machine one busy neighbour changes absolute rates, and thread scaling most of all.
inline double load_average_1min() {
  std::ifstream in("/proc/loadavg");
  double load = -1;
  in >> load;
  return load;
}

// `ogmp bench ppo`: the learner (rollout inference + PPO update) on synthetic data against an
// Eigen sgemm peak measured in the same run; with `peer`, the PyTorch peer on the same sizes.
struct PpoBenchOptions {
  int envs = 4096, steps = 32, obs = 41, actions = 12, threads = 0;  // threads 0 = all cores
  std::string memory = "lstm";
  int hidden = 128;
  int epochs = 5, minibatches = 4, chunk_envs = 64, rounds = 3;
  int episode_steps = 450;  // BH soccer: 15 s at 30 Hz
  bool peer = false;
  std::string peer_script, peer_python = "/usr/bin/python3";  // script "" = bench/peers/ppo_torch.py
};
nlohmann::json run_ppo_bench(const PpoBenchOptions& o);
void print_ppo_bench(const nlohmann::json& j);

#ifdef OGMP_HAVE_ENGINE
// `ogmp bench engine`: pool (1 thread), bare Bullet loop (1 thread), pool (K threads).
struct EngineBenchOptions {
  std::string robot, object = "soccer_ball";
  int envs = 256;
  int threads = 0;  // K; 0 = all cores
  int steps = 20;
  int rounds = 5;
};
nlohmann::json run_engine_bench(const EngineBenchOptions& o);
void print_engine_bench(const nlohmann::json& j);

// `ogmp bench task`: oracle + observation + reward time against the physics time.
struct TaskBenchOptions {
  std::string task = "soccer-kick", robot = "berkeley_humanoid";
  int envs = 256, steps = 200, threads = 0;
};
nlohmann::json run_task_bench(const TaskBenchOptions& o);
void print_task_bench(const nlohmann::json& j);

// `ogmp bench mujoco`: MuJoCo's us per substep per env against a 1-thread WorldPool on the
// same robot, targets and trajectory. Without MuJoCo (or without an MJCF for the robot) the
// JSON holds "skipped": the reason, and nothing is measured.
struct MujocoBenchOptions {
  std::string robot = "berkeley_humanoid";
  int envs = 64, steps = 50, rounds = 3;
  // rad: targets = default pose + wobble N(0, 1) per joint and step (the wobble of `ogmp bench
  // task`); 0 = the default pose held, as `ogmp bench engine` (under the TOML's gains the
  // Berkeley Humanoid falls within 10 s from 0.02 rad on, in both engines).
  float wobble = 0.0f;
  // Bullet-only physics levers, to time what they buy (both change the physics, so training
  // keeps the defaults): PGS iterations, and the contact processing threshold of the robot's
  // colliders (m; unset: Bullet's default, every manifold point is solved).
  int solver_iterations = 0;  // 0: the scene's (SceneSpec, 10)
  std::optional<double> contact_threshold;
};
nlohmann::json run_mujoco_bench(const MujocoBenchOptions& o);
void print_mujoco_bench(const nlohmann::json& j);
#endif

}  // namespace ogmp::tools
