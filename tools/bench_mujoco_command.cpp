// `ogmp bench mujoco --robot R [--envs N] [--steps S] [--rounds K] [--wobble W]
//   [--solver-iterations I] [--contact-threshold M] [--json FILE]`:
// Bullet (a WorldPool on 1 thread) against MuJoCo 2.2 (Debian's libmujoco-dev) stepping an
// equivalent model of the same robot, bench/mujoco/<robot>.xml, in the same run: same envs,
// same dt and decimation, the same explicit PD computed by us every substep (the engine's
// pd_torque, written to MuJoCo's qfrc_applied), the same targets (the default pose, as
// `ogmp bench engine`, plus W N(0, 1) per joint and step if --wobble W > 0, the wobble of
// `ogmp bench task`), the same soccer ball. Reports each
// engine's us per substep per env and ours / MuJoCo (target <= 1.2; HECTOR 1.0). The phases
// alternate for
// --rounds rounds; the fastest round of each counts.
//
// A comparison is only meaningful if both robots stand: a separate 10 s run of 8 envs under
// the same PD and wobble records each engine's lowest base height, reported beside the timing.
#include <cstdio>
#include <memory>
#include <string>

#include "bench/runs/mujoco_bench.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

using bench::MujocoBenchOptions;

struct MujocoFlags {
  MujocoBenchOptions options;
  std::string json;
};

void bench_mujoco(const MujocoFlags& flags) {
  const nlohmann::json j = bench::run_mujoco_bench(flags.options);
  if (j.contains("skipped")) throw Error("bench mujoco: " + j["skipped"].get<std::string>());
  bench::print_mujoco_bench(j);
  if (!flags.json.empty()) {
    write_file_atomic(flags.json, j.dump(2) + "\n");
    std::printf("Wrote %s\n", flags.json.c_str());
  }
}

}  // namespace

void add_bench_mujoco_command(CLI::App& bench_app) {
  auto flags = std::make_shared<MujocoFlags>();
  CLI::App* cmd = bench_app.add_subcommand(
      "mujoco",
      "Bullet WorldPool against MuJoCo on an equivalent model (us per substep, 1 thread each)");
  cmd->add_option("--robot", flags->options.robot, "Robot with a model in bench/mujoco/<robot>.xml")
      ->capture_default_str();
  cmd->add_option("--envs", flags->options.envs, "Envs per engine")->capture_default_str();
  cmd->add_option("--steps", flags->options.steps, "Env steps per timed phase")
      ->capture_default_str();
  cmd->add_option("--rounds", flags->options.rounds,
                  "Timed rounds per engine, alternating; the fastest counts")
      ->capture_default_str();
  cmd->add_option("--wobble", flags->options.wobble,
                  "Target noise around the default pose (rad, N(0,1) scale)")
      ->capture_default_str();
  cmd->add_option("--solver-iterations", flags->options.solver_iterations,
                  "Bullet PGS iterations (default: the engine's 10); changes the physics")
      ->check(positive_count());
  cmd->add_option_function<double>(
         "--contact-threshold", [flags](const double& m) { flags->options.contact_threshold = m; },
         "Bullet contact processing threshold of the robot's colliders, m (default: "
         "Bullet's, every manifold point solved); changes the physics")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--contact-solver", flags->options.contact_solver,
                  "Bullet's contact rows: bullet (Bullet's per-row passes) or ogmp (one "
                  "factorised inertia per substep, engine/contact_solver.hpp)")
      ->check(CLI::IsMember({"bullet", "ogmp"}))
      ->capture_default_str();
  cmd->add_flag("--contact-reduction", flags->options.contact_reduction,
                "ogmp solver: rows only for the points spanning each sole's support polygon "
                "(env.contact_reduction); changes the physics");
  cmd->add_option("--warm-start", flags->options.warm_start,
                  "ogmp solver: start each contact point's rows from this fraction of their last "
                  "impulses, scaled by Bullet's articulated rule (0 = off; not a training "
                  "setting); changes the physics")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--json", flags->json, "Write the results as JSON to this file");
  cmd->callback([flags] { bench_mujoco(*flags); });
}

}  // namespace ogmp::tools
