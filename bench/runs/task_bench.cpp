#include "bench/runs/task_bench.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/runs/bench_table.hpp"
#include "common/files.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::bench {

nlohmann::json run_task_bench(const TaskBenchOptions& f) {
  if (f.envs < 1 || f.steps < 1) throw Error("--envs and --steps must be positive");
  if (!tasks::is_loco_manipulation_task(f.task))
    throw Error("bench task: '" + f.task + "' is not a loco-manipulation task");
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(threads));
  Config config = tasks::load_task_config(f.task);
  if (!f.robot.empty()) config.set("robot=" + f.robot, "--robot " + f.robot);
  tasks::LocoManipulationSettings s = tasks::LocoManipulationSettings::from_config(config);
  s.num_envs = f.envs;
  tasks::LocoManipulationEnv env(s);
  env.reset(1);
  // Default pose plus a deterministic wobble, so that contacts and terminations happen.
  const Eigen::MatrixXf q0 =
      env.pool().robot().default_joint_pos.cast<float>().replicate(1, f.envs);
  Eigen::MatrixXf actions = q0;
  Rng rng(7, 7);
  const int warmup = std::min(20, f.steps);
  for (int t = 0; t < warmup; ++t) env.step(q0);
  const double physics0 = env.physics_seconds(), task0 = env.task_seconds();
  for (int t = 0; t < f.steps; ++t) {
    for (Eigen::Index i = 0; i < actions.size(); ++i)
      actions.data()[i] = q0.data()[i] + 0.1f * rng.normal();
    env.step(actions);
    if ((t + 1) % 50 == 0) std::fprintf(stderr, "  step %d/%d\n", t + 1, f.steps);
  }
  const double physics = env.physics_seconds() - physics0, task = env.task_seconds() - task0;
  const double env_steps = static_cast<double>(f.envs) * f.steps;
  const double ratio = task / physics;
  nlohmann::json j;
  j["task"] = f.task;
  j["robot"] = s.robot;
  j["envs"] = f.envs;
  j["steps"] = f.steps;
  j["threads"] = threads;
  j["physics_us_per_env_step"] = 1e6 * physics / env_steps;
  j["task_us_per_env_step"] = 1e6 * task / env_steps;
  j["task_over_physics"] = ratio;
  return j;
}

void print_task_bench(const nlohmann::json& j) {
  char title[256];
  std::snprintf(title, sizeof title, "bench task: %s with %s, %d envs x %d steps, %d threads",
                j["task"].get<std::string>().c_str(), j["robot"].get<std::string>().c_str(),
                j["envs"].get<int>(), j["steps"].get<int>(), j["threads"].get<int>());
  BenchTable(title)
      .row("physics", fixed(j["physics_us_per_env_step"], 2), "us per env step")
      .row("oracle+obs+reward", fixed(j["task_us_per_env_step"], 2), "us per env step")
      .row("task / physics", fixed(100.0 * j["task_over_physics"].get<double>(), 2) + " %",
           "(target <= 3 %)")
      .print();
}

}  // namespace ogmp::bench
