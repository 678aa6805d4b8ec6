// `ogmp bench all [--json FILE] [--robots R,...] [--threads K]`: every benchmark in one process
// at modest sizes (a few minutes on 2 cores), each figure beside the ratio it is judged by,
// all measured in this run:
//   engine   per robot: pool / bare Bullet loop (overhead), pool 1 thread / K threads (scaling)
//   task     oracle + observation + reward time / physics time (soccer-kick, Berkeley Humanoid)
//   ppo      `ogmp bench ppo` itself (update and rollout inference; achieved / sgemm peak)
//   mujoco   Bullet us per substep / MuJoCo's on the same robot (skipped without MuJoCo)
//   end_to_end  training iterations of soccer-kick with the Berkeley Humanoid: env, inference
//            and learner shares of the iteration, env steps/s per core, per learner-products
//            variant
// The 1-minute load average is recorded with every section.
#include <cstdio>
#include <memory>
#include <string>

#include "bench/runs/all_bench.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

struct AllFlags {
  bench::AllBenchOptions options;
  std::string json;
};

void bench_all(const AllFlags& f) {
  const nlohmann::json all = bench::run_all_bench(f.options);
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
  cmd->add_option("--robots", flags->options.robots, "Robots for the engine section")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--threads", flags->options.threads, "Threads, 0 = all cores")
      ->check(thread_count());
  cmd->add_option("--engine-envs", flags->options.engine_envs, "Envs per engine benchmark")
      ->capture_default_str();
  cmd->add_option("--engine-steps", flags->options.engine_steps, "Steps per engine phase")
      ->capture_default_str();
  cmd->add_option("--task-envs", flags->options.task_envs, "Envs of the task benchmark")
      ->capture_default_str();
  cmd->add_option("--task-steps", flags->options.task_steps, "Steps of the task benchmark")
      ->capture_default_str();
  cmd->add_option("--ppo-envs", flags->options.ppo_envs, "Envs of the PPO benchmark")
      ->capture_default_str();
  cmd->add_option("--mujoco-envs", flags->options.mujoco_envs, "Envs of the MuJoCo comparison")
      ->capture_default_str();
  cmd->add_option("--mujoco-steps", flags->options.mujoco_steps,
                  "Steps per MuJoCo comparison phase")
      ->capture_default_str();
  cmd->add_option("--e2e-envs", flags->options.e2e_envs, "Envs of the end-to-end iterations")
      ->capture_default_str();
  cmd->add_option("--e2e-iterations", flags->options.e2e_iterations,
                  "End-to-end training iterations (the last is reported)")
      ->capture_default_str();
  cmd->add_option("--e2e-products", flags->options.e2e_products,
                  "Learner products of the end-to-end iterations: eigen, onednn-fp32, onednn-bf16 "
                  "(comma-separated, iterations interleaved; default every one this build and CPU "
                  "runs)");
  cmd->add_option("--e2e-set", flags->options.e2e_set,
                  "Override one config key of the end-to-end iterations, e.g. --e2e-set "
                  "env.contact_solver=bullet (repeatable)");
  cmd->add_option("--sections", flags->options.sections,
                  "Sections to run: engine, task, ppo, mujoco, end_to_end (default all)")
      ->delimiter(',');
  cmd->callback([flags] {
    if (flags->options.e2e_iterations < 1)
      throw Error("bench all: --e2e-iterations must be at least 1");
    bench_all(*flags);
  });
}

}  // namespace ogmp::tools
