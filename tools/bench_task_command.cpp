// `ogmp bench task`: what the oracle, observation and reward code costs next to the physics,
// measured in the same run on the same envs (target: at most 3% of the physics time).
#include <cstdio>
#include <memory>
#include <string>

#include "bench/runs/task_bench.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

using bench::TaskBenchOptions;

struct TaskBenchFlags {
  TaskBenchOptions options;
  std::string json;
};

void bench_task(const TaskBenchFlags& flags) {
  const nlohmann::json j = bench::run_task_bench(flags.options);
  bench::print_task_bench(j);
  if (!flags.json.empty()) write_file_atomic(flags.json, j.dump(2) + "\n");
}

}  // namespace

void add_bench_task_command(CLI::App& bench) {
  auto flags = std::make_shared<TaskBenchFlags>();
  CLI::App* cmd = bench.add_subcommand(
      "task", "Oracle + observation + reward cost against the physics, in one run");
  cmd->add_option("--task", flags->options.task, "Loco-manipulation task")->capture_default_str();
  cmd->add_option("--robot", flags->options.robot, "Robot (default: the task's, from its TOML)");
  cmd->add_option("--envs", flags->options.envs, "Environments")->capture_default_str();
  cmd->add_option("--steps", flags->options.steps, "Measured env steps")->capture_default_str();
  cmd->add_option("--threads", flags->options.threads, "Threads, 0 = all cores")
      ->check(thread_count());
  cmd->add_option("--json", flags->json, "Write the figures as JSON");
  cmd->callback([flags] { bench_task(*flags); });
}

}  // namespace ogmp::tools
