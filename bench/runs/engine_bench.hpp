#pragma once
// `ogmp bench engine --robot R [--object O] [--envs N] [--threads K] [--steps S] [--json FILE]`:
// physics throughput of the WorldPool, and two ratios measured in the same run on the same
// worlds and the same trajectory (every phase starts from the same reset state, and stepping is
// deterministic, so each phase simulates exactly the same contacts):
//   overhead_ratio = pool on 1 thread / a bare loop calling the same per-env substeps on 1 thread
//   thread_scaling = pool on 1 thread / pool on K threads
// Each phase runs `--rounds` times interleaved; the fastest round counts (least disturbed by
// other work on the machine).
#include <nlohmann/json.hpp>
#include <string>

namespace ogmp::bench {

// `ogmp bench engine`: pool (1 thread), bare Bullet loop (1 thread), pool (K threads).
struct EngineBenchOptions {
  std::string robot, object = "soccer_ball";
  int envs = 256;
  int threads = 0;  // K; 0 = all cores
  int steps = 20;
  int rounds = 5;
  std::string contact_solver = "bullet";  // env.contact_solver: "bullet" | "ogmp"
};
nlohmann::json run_engine_bench(const EngineBenchOptions& o);
void print_engine_bench(const nlohmann::json& j);

}  // namespace ogmp::bench
