// `ogmp bench all [--json FILE] [--robots R,...] [--threads K]`: every benchmark in one process
// at modest sizes (a few minutes on 2 cores), each figure beside the ratio it is judged by,
// all measured in this run:
//   engine   per robot: pool / bare Bullet loop (overhead), pool 1 thread / K threads (scaling)
//   task     oracle + observation + reward time / physics time (soccer-kick, Berkeley Humanoid)
//   ppo      `ogmp bench ppo` itself (update and rollout inference; achieved / sgemm peak)
//   mujoco   Bullet us per substep / MuJoCo's on the same robot (skipped without MuJoCo)
//   end_to_end  training iterations of soccer-kick with the Berkeley Humanoid: env, inference
//            and learner shares of the iteration, env steps/s per core
// The 1-minute load average is recorded with every section.
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/files.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"
#include "tools/bench_runs.hpp"
#include "tools/commands.hpp"
#include "tools/learner_settings.hpp"

namespace ogmp::tools {
namespace {

struct AllFlags {
  std::string json;
  std::vector<std::string> robots = {"hector_v1", "berkeley_humanoid", "unitree_g1", "unitree_h1"};
  int threads = 0;
  // About 2 minutes in all on 2 cores.
  int engine_envs = 256, engine_steps = 20, engine_rounds = 3;
  int task_envs = 256, task_steps = 200;
  int ppo_envs = 4096, ppo_steps = 32, ppo_rounds = 1;
  int mujoco_envs = 64, mujoco_steps = 50, mujoco_rounds = 3;
  int e2e_envs = 1024, e2e_iterations = 3;  // soccer-kick's own env.num_envs
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Training iterations of soccer-kick with the Berkeley Humanoid as `ogmp train` builds them:
// the task's own config (policy, PPO, rollout length), `envs` envs, `threads` threads.
nlohmann::json run_end_to_end(const AllFlags& f, int threads) {
  Config config = tasks::load_task_config("soccer-kick");
  config.set("robot=berkeley_humanoid", "bench all");
  config.set("env.num_envs=" + std::to_string(f.e2e_envs), "bench all");
  const rl::PpoConfig ppo = ppo_config_from(config);
  const rl::RunnerConfig rc = runner_config_from(config);
  std::unique_ptr<rl::VecEnv> env = tasks::make_env(config);
  const rl::EnvSpec& spec = env->spec();
  const rl::ActorCriticSpec model = policy_spec_from(config, spec.obs_dim, spec.action_dim);
  rl::Runner runner(*env, model, ppo, rc);
  const auto* loco = dynamic_cast<const tasks::LocoManipulationEnv*>(env.get());
  nlohmann::json j;
  j["task"] = "soccer-kick";
  j["robot"] = "berkeley_humanoid";
  j["envs"] = spec.num_envs;
  j["steps_per_env"] = rc.steps_per_env;
  j["threads"] = threads;
  j["memory"] = config.string("policy.memory");
  nlohmann::json iterations = nlohmann::json::array();
  for (int it = 0; it < f.e2e_iterations; ++it) {
    std::fprintf(stderr, "bench all: end to end: iteration %d/%d (%d envs x %d steps)\n", it + 1,
                 f.e2e_iterations, spec.num_envs, rc.steps_per_env);
    const double physics0 = loco ? loco->physics_seconds() : 0,
                 task0 = loco ? loco->task_seconds() : 0;
    const double load = load_average_1min();
    const rl::IterationLog log = runner.iterate();
    nlohmann::json l;
    l["env_steps"] = static_cast<double>(spec.num_envs) * rc.steps_per_env;
    l["seconds_total"] = log.seconds_total;
    l["seconds_env"] = log.seconds_env;
    l["seconds_inference"] = log.seconds_inference;
    l["seconds_learner"] = log.seconds_learner;
    if (loco) {
      l["seconds_physics"] = loco->physics_seconds() - physics0;  // inside seconds_env
      l["seconds_task"] =
          loco->task_seconds() - task0;  // oracle + obs + reward, inside seconds_env
    }
    l["env_steps_per_s"] = log.steps_per_s;
    l["env_steps_per_s_per_core"] = log.steps_per_s / threads;
    l["load_average_1min"] = load;
    iterations.push_back(l);
  }
  j["iterations"] = iterations;
  j["last"] = iterations.back();  // the first iteration also pays first-touch page faults
  return j;
}

void print_end_to_end(const nlohmann::json& j) {
  const nlohmann::json& l = j["last"];
  const double total = l["seconds_total"].get<double>();
  std::printf(
      "bench all: end to end, %s with %s, %d envs x %d steps, %s policy, %d threads (last of %zu "
      "iterations)\n",
      j["task"].get<std::string>().c_str(), j["robot"].get<std::string>().c_str(),
      j["envs"].get<int>(), j["steps_per_env"].get<int>(), j["memory"].get<std::string>().c_str(),
      j["threads"].get<int>(), j["iterations"].size());
  std::printf("  iteration            %8.2f s\n", total);
  std::printf("  env (physics+task)   %8.2f s  %5.1f %%", l["seconds_env"].get<double>(),
              100 * l["seconds_env"].get<double>() / total);
  if (l.contains("seconds_physics")) {
    std::printf("   (physics %.2f s, oracle+obs+reward %.2f s)", l["seconds_physics"].get<double>(),
                l["seconds_task"].get<double>());
  }
  std::printf("\n  inference            %8.2f s  %5.1f %%\n", l["seconds_inference"].get<double>(),
              100 * l["seconds_inference"].get<double>() / total);
  std::printf("  learner (PPO update) %8.2f s  %5.1f %%\n", l["seconds_learner"].get<double>(),
              100 * l["seconds_learner"].get<double>() / total);
  std::printf("  env steps/s          %8.0f\n", l["env_steps_per_s"].get<double>());
  std::printf("  env steps/s per core %8.0f     target >= 8000\n",
              l["env_steps_per_s_per_core"].get<double>());
}

void bench_all(const AllFlags& f) {
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(threads));
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json all;
  all["threads"] = threads;
  all["load_average_1min_start"] = load_average_1min();

  nlohmann::json engine = nlohmann::json::array();
  for (const std::string& robot : f.robots) {
    EngineBenchOptions o;
    o.robot = robot;
    o.envs = f.engine_envs;
    o.steps = f.engine_steps;
    o.rounds = f.engine_rounds;
    o.threads = threads;
    nlohmann::json j = run_engine_bench(o);
    j["load_average_1min"] = load_average_1min();
    // Growth of the resident set: only the first robot's is its own; later pools reuse pages
    // the earlier ones freed. `ogmp bench engine` on one robot gives the real figure.
    j["bytes_per_env_meaningful"] = engine.empty();
    print_engine_bench(j);
    engine.push_back(j);
  }
  all["engine"] = engine;

  TaskBenchOptions t;
  t.envs = f.task_envs;
  t.steps = f.task_steps;
  t.threads = threads;
  all["task"] = run_task_bench(t);
  all["task"]["load_average_1min"] = load_average_1min();
  print_task_bench(all["task"]);

  PpoBenchOptions p;
  p.envs = f.ppo_envs;
  p.steps = f.ppo_steps;
  p.rounds = f.ppo_rounds;
  p.threads = threads;
  all["ppo"] = run_ppo_bench(p);
  all["ppo"]["load_average_1min"] = load_average_1min();
  print_ppo_bench(all["ppo"]);

  MujocoBenchOptions m;
  m.envs = f.mujoco_envs;
  m.steps = f.mujoco_steps;
  m.rounds = f.mujoco_rounds;
  all["mujoco"] = run_mujoco_bench(m);
  print_mujoco_bench(all["mujoco"]);

  all["end_to_end"] = run_end_to_end(f, threads);
  print_end_to_end(all["end_to_end"]);

  all["seconds"] = seconds_since(t0);
  all["load_average_1min_end"] = load_average_1min();
  std::printf("bench all: %.0f s, load average %.2f -> %.2f\n", all["seconds"].get<double>(),
              all["load_average_1min_start"].get<double>(),
              all["load_average_1min_end"].get<double>());
  if (!f.json.empty()) {
    write_file_atomic(f.json, all.dump(2) + "\n");
    std::printf("Wrote %s\n", f.json.c_str());
  }
}

}  // namespace

void add_bench_all_command(CLI::App& bench_app) {
  auto flags = std::make_shared<AllFlags>();
  CLI::App* cmd = bench_app.add_subcommand("all",
                                           "Engine, task kernels, PPO, the MuJoCo peer and an "
                                           "end-to-end training iteration, in one run");
  cmd->add_option("--json", flags->json, "Write every section's results as JSON to this file");
  cmd->add_option("--robots", flags->robots, "Robots for the engine section")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--threads", flags->threads, "Threads, 0 = all cores");
  cmd->add_option("--engine-envs", flags->engine_envs, "Envs per engine benchmark")
      ->capture_default_str();
  cmd->add_option("--engine-steps", flags->engine_steps, "Steps per engine phase")
      ->capture_default_str();
  cmd->add_option("--task-envs", flags->task_envs, "Envs of the task benchmark")
      ->capture_default_str();
  cmd->add_option("--task-steps", flags->task_steps, "Steps of the task benchmark")
      ->capture_default_str();
  cmd->add_option("--ppo-envs", flags->ppo_envs, "Envs of the PPO benchmark")
      ->capture_default_str();
  cmd->add_option("--mujoco-envs", flags->mujoco_envs, "Envs of the MuJoCo comparison")
      ->capture_default_str();
  cmd->add_option("--mujoco-steps", flags->mujoco_steps, "Steps per MuJoCo comparison phase")
      ->capture_default_str();
  cmd->add_option("--e2e-envs", flags->e2e_envs, "Envs of the end-to-end iterations")
      ->capture_default_str();
  cmd->add_option("--e2e-iterations", flags->e2e_iterations,
                  "End-to-end training iterations (the last is reported)")
      ->capture_default_str();
  cmd->callback([flags] {
    if (flags->e2e_iterations < 1) throw Error("bench all: --e2e-iterations must be at least 1");
    bench_all(*flags);
  });
}

}  // namespace ogmp::tools
