#pragma once
// `ogmp bench task`: what the oracle, observation and reward code costs next to the physics,
// measured in the same run on the same envs (target: at most 3% of the physics time).
#include <nlohmann/json.hpp>
#include <string>

namespace ogmp::bench {

// `ogmp bench task`: oracle + observation + reward time against the physics time.
struct TaskBenchOptions {
  std::string task = "soccer-kick";
  std::string robot;  // "": the task's default robot (its TOML's `robot`)
  int envs = 256, steps = 200, threads = 0;
};
nlohmann::json run_task_bench(const TaskBenchOptions& o);
void print_task_bench(const nlohmann::json& j);

}  // namespace ogmp::bench
