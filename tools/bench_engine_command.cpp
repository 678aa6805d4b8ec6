// `ogmp bench engine --robot R [--object O] [--envs N] [--threads K] [--steps S] [--json FILE]`:
// physics throughput of the WorldPool, and two ratios measured in the same run on the same
// worlds and the same trajectory (every phase starts from the same reset state, and stepping is
// deterministic, so each phase simulates exactly the same contacts):
//   overhead_ratio = pool on 1 thread / a bare loop calling the same per-env substeps on 1 thread
//   thread_scaling = pool on 1 thread / pool on K threads
// Each phase runs `--rounds` times interleaved; the fastest round counts (least disturbed by
// other work on the machine).
#include <cstdio>
#include <memory>
#include <string>

#include "bench/runs/engine_bench.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

using bench::EngineBenchOptions;

struct BenchFlags {
  EngineBenchOptions options;
  std::string json;
};

void bench_engine(const BenchFlags& flags) {
  const nlohmann::json j = bench::run_engine_bench(flags.options);
  bench::print_engine_bench(j);
  if (!flags.json.empty()) {
    write_file_atomic(flags.json, j.dump(2) + "\n");
    std::printf("Wrote %s\n", flags.json.c_str());
  }
}

}  // namespace

void add_bench_engine_command(CLI::App& bench_app) {
  auto flags = std::make_shared<BenchFlags>();
  CLI::App* cmd = bench_app.add_subcommand(
      "engine", "WorldPool physics throughput, pool overhead and thread scaling");
  cmd->add_option("--robot", flags->options.robot, "Robot (assets/robots/<name>.toml)")->required();
  cmd->add_option("--object", flags->options.object,
                  "Object in every env (assets/objects/<name>.toml, or none)");
  cmd->add_option("--envs", flags->options.envs, "Number of envs (default 256)");
  cmd->add_option("--threads", flags->options.threads,
                  "Worker threads for the K-thread phase, 0 = all cores")
      ->check(thread_count());
  cmd->add_option("--steps", flags->options.steps, "Env steps per timed phase (default 20)");
  cmd->add_option("--rounds", flags->options.rounds,
                  "Timed rounds; the fastest counts (default 5)");
  cmd->add_option(
         "--contact-solver", flags->options.contact_solver,
         "Contact rows: bullet (Bullet's per-row passes) or ogmp (engine/contact_solver.hpp)")
      ->check(CLI::IsMember({"bullet", "ogmp"}))
      ->capture_default_str();
  cmd->add_option("--json", flags->json, "Write the results as JSON to this file");
  cmd->callback([flags] { bench_engine(*flags); });
}

}  // namespace ogmp::tools
