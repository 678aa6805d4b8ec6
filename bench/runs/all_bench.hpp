#pragma once
// `ogmp bench all [--json FILE] [--robots R,...] [--threads K]`: every benchmark in one process
// at modest sizes (a few minutes on 2 cores), each figure beside the ratio it is judged by,
// all measured in this run:
//   engine   per robot: pool / bare Bullet loop (overhead), pool 1 thread / K threads (scaling)
//   task     oracle + observation + reward time / physics time (soccer-kick, Berkeley Humanoid)
//   ppo      `ogmp bench ppo` itself (update and rollout inference; achieved / sgemm peak)
//   mujoco   Bullet us per substep / MuJoCo's on the same robot (skipped without MuJoCo)
//   end_to_end  training iterations of soccer-kick with the Berkeley Humanoid: env, inference
//            and learner shares of the iteration, env steps/s per core, once per learner-products
//            variant (eigen, onednn-fp32, onednn-bf16), their iterations interleaved
// The 1-minute load average is recorded with every section.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ogmp::bench {

struct AllBenchOptions {
  std::vector<std::string> robots = {"hector_v1", "berkeley_humanoid", "unitree_g1", "unitree_h1"};
  int threads = 0;
  // About 2 minutes in all on 2 cores.
  int engine_envs = 256, engine_steps = 20, engine_rounds = 3;
  int task_envs = 256, task_steps = 200;
  int ppo_envs = 4096, ppo_steps = 32, ppo_rounds = 1;
  int mujoco_envs = 64, mujoco_steps = 50, mujoco_rounds = 3;
  int e2e_envs = 1024, e2e_iterations = 3;  // soccer-kick's own env.num_envs
  // Learner products of the end-to-end section, one training setup each, iterations
  // interleaved: "eigen,onednn-fp32,onednn-bf16" or a part; empty = every one this build and CPU
  // runs.
  std::string e2e_products;
  // Config overrides of the end-to-end section ("env.contact_solver=bullet"), applied after the
  // bench's own settings, as `ogmp train --set` applies them.
  std::vector<std::string> e2e_set;
  // Sections to run (engine, task, ppo, mujoco, end_to_end); empty = all.
  std::vector<std::string> sections;
};
// Runs every section, printing each as it finishes; returns them all as one JSON document.
nlohmann::json run_all_bench(const AllBenchOptions& o);

}  // namespace ogmp::bench
