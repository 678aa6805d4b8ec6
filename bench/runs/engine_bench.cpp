#include "bench/runs/engine_bench.hpp"

#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/runs/bench_scene.hpp"
#include "bench/runs/bench_table.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/bullet_world.hpp"
#include "engine/world_pool.hpp"

namespace ogmp::bench {
namespace {

using engine::RowArrayXXf;
using engine::WorldPool;

// Resident set size of this process, from /proc/self/statm.
size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<size_t>(sysconf(_SC_PAGESIZE));
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double time_pool(WorldPool& pool, const RowArrayXXf& targets, int steps, int threads) {
  pool.reset_all();
  tbb::task_arena arena(threads);
  const auto start = std::chrono::steady_clock::now();
  arena.execute([&] {
    for (int s = 0; s < steps; ++s) pool.step(targets);
  });
  return seconds_since(start);
}

// The same physics without the pool: a plain loop over envs and substeps on this thread, no
// TBB, no state written, no sanity checks, no contact scan. Targets are pre-clamped.
double time_bare_loop(WorldPool& pool, const RowArrayXXf& targets, int steps) {
  pool.reset_all();
  RowArrayXXf torque(1, pool.num_joints());
  const int decimation = pool.scene().decimation;
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    for (int i = 0; i < pool.num_envs(); ++i) {
      engine::EnvWorld& world = pool.env_world(i);
      for (int k = 0; k < decimation; ++k) world.substep(targets.row(i).data(), torque.data());
    }
  }
  return seconds_since(start);
}

}  // namespace

nlohmann::json run_engine_bench(const EngineBenchOptions& f) {
  if (f.envs < 1 || f.steps < 1 || f.rounds < 1) {
    throw Error("bench engine: --envs, --steps and --rounds must be positive");
  }
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  std::fprintf(stderr, "bench engine: building %d worlds of %s + %s ...\n", f.envs, f.robot.c_str(),
               f.object.c_str());
  const size_t rss_before = resident_bytes();
  engine::SceneSpec scene = bench_scene(f.robot, f.object);
  scene.contact_solver =
      engine::parse_contact_solver(f.contact_solver, "bench engine: --contact-solver");
  WorldPool pool(scene, f.envs, /*seed=*/1);
  const engine::RobotModel& robot = pool.robot();
  // The robots stand at their default pose: steady foot contacts, as in training's early phase.
  RowArrayXXf targets(f.envs, robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) {
    targets.col(j).setConstant(static_cast<float>(
        std::clamp(robot.default_joint_pos(j), -robot.action_clamp, robot.action_clamp)));
  }
  time_pool(pool, targets, std::max(1, f.steps / 5), threads);  // warm-up: lazily built manifolds
  const size_t rss_after = resident_bytes();
  const double bytes_per_env = double(rss_after > rss_before ? rss_after - rss_before : 0) / f.envs;

  double pool_1 = 1e300, bare_1 = 1e300, pool_k = 1e300;
  for (int r = 0; r < f.rounds; ++r) {
    std::fprintf(stderr, "bench engine: round %d/%d: pool x1 thread, bare loop, pool x%d threads\n",
                 r + 1, f.rounds, threads);
    pool_1 = std::min(pool_1, time_pool(pool, targets, f.steps, 1));
    bare_1 = std::min(bare_1, time_bare_loop(pool, targets, f.steps));
    pool_k = std::min(pool_k, time_pool(pool, targets, f.steps, threads));
  }
  const double decimation = pool.scene().decimation;
  const double env_steps = double(f.envs) * f.steps;
  nlohmann::json j;
  j["robot"] = f.robot;
  j["object"] = f.object;
  j["contact_solver"] = f.contact_solver;
  j["envs"] = f.envs;
  j["threads"] = threads;
  j["steps"] = f.steps;
  j["rounds"] = f.rounds;
  j["decimation"] = pool.scene().decimation;
  j["physics_dt"] = pool.scene().physics_dt;
  j["env_steps_per_s"] = env_steps / pool_k;
  j["substeps_per_s"] = env_steps * decimation / pool_k;
  j["us_per_substep_per_env"] = pool_k * 1e6 / (env_steps * decimation);
  j["us_per_substep_per_env_1_thread"] = pool_1 * 1e6 / (env_steps * decimation);
  j["overhead_ratio"] = pool_1 / bare_1;
  j["thread_scaling"] = pool_1 / pool_k;
  j["bytes_per_env"] = bytes_per_env;
  j["gib_for_4096_envs"] = bytes_per_env * 4096 / (1024.0 * 1024.0 * 1024.0);
  j["seconds"] = {
      {"pool_1_thread", pool_1}, {"bare_loop_1_thread", bare_1}, {"pool_k_threads", pool_k}};
  j["unstable_resets"] = pool.counters().unstable_resets;
  return j;
}

void print_engine_bench(const nlohmann::json& j) {
  const std::string threads = std::to_string(j["threads"].get<int>());
  char title[256];
  std::snprintf(
      title, sizeof title,
      "ogmp bench engine: %s + %s, %d envs, %d steps x %d substeps (dt %.5f s), best of %d",
      j["robot"].get<std::string>().c_str(), j["object"].get<std::string>().c_str(),
      j["envs"].get<int>(), j["steps"].get<int>(), j["decimation"].get<int>(),
      j["physics_dt"].get<double>(), j["rounds"].get<int>());
  BenchTable(title)
      .row("env steps/s (" + threads + " threads)", fixed(j["env_steps_per_s"], 0))
      .row("substeps/s (" + threads + " threads)", fixed(j["substeps_per_s"], 0))
      .row("us per substep per env (" + threads + " thr)", fixed(j["us_per_substep_per_env"], 2))
      .row("us per substep per env (1 thr)", fixed(j["us_per_substep_per_env_1_thread"], 2))
      .row("overhead_ratio (pool / bare)", fixed(j["overhead_ratio"], 3), "target <= 1.05")
      .row("thread_scaling (" + threads + " vs 1)", fixed(j["thread_scaling"], 3),
           "target >= 1.85 at 2")
      .row("bytes_per_env", fixed(j["bytes_per_env"], 0),
           cat("(", fixed(j["gib_for_4096_envs"], 2), " GiB for 4096 envs, target <= 4)"))
      .print();
}

}  // namespace ogmp::bench
