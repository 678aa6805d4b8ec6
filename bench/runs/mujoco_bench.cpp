#include "bench/runs/mujoco_bench.hpp"

#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/runs/bench_scene.hpp"
#include "bench/runs/bench_table.hpp"
#include "bench/runs/load_average.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "common/rng.hpp"
#include "engine/bullet_world.hpp"
#include "engine/contact_solver.hpp"
#include "engine/world_pool.hpp"
#ifdef OGMP_HAVE_MUJOCO
#include "bench/mujoco/mujoco_peer.hpp"
#endif

namespace ogmp::bench {
namespace {

using engine::RowArrayXXf;

#ifdef OGMP_HAVE_MUJOCO
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Targets for `steps` control steps of `envs` envs (N x J each): the default pose plus
// wobble N(0, 1) from one fixed stream, clamped as WorldPool clamps them.
std::vector<RowArrayXXf> wobble_targets(const engine::RobotModel& robot, int envs, int steps,
                                        float wobble) {
  Rng rng(7, 7);
  const int J = robot.num_joints();
  std::vector<RowArrayXXf> out(static_cast<size_t>(steps), RowArrayXXf(envs, J));
  const float clamp = static_cast<float>(robot.action_clamp);
  for (RowArrayXXf& t : out) {
    for (int i = 0; i < envs; ++i) {
      for (int j = 0; j < J; ++j) {
        const float q = static_cast<float>(robot.default_joint_pos(j)) + wobble * rng.normal();
        t(i, j) = std::clamp(q, -clamp, clamp);
      }
    }
  }
  return out;
}

struct Heights {
  double bullet_min = 1e300, mujoco_min = 1e300, bullet_final = 0, mujoco_final = 0;
};

// 10 s of both engines on a few envs: the lowest base height over all envs and steps, and the
// mean at the end.
Heights stand_check(const engine::SceneSpec& scene, const std::filesystem::path& mjcf,
                    float wobble) {
  constexpr int kEnvs = 8;
  const int steps = static_cast<int>(10.0 / (scene.physics_dt * scene.decimation) + 0.5);
  engine::WorldPool pool(scene, kEnvs, /*seed=*/1);
  MujocoPool peer(mjcf, pool.scene(), kEnvs);
  const std::vector<RowArrayXXf> targets = wobble_targets(pool.robot(), kEnvs, steps, wobble);
  Heights h;
  tbb::task_arena arena(1);
  for (int s = 0; s < steps; ++s) {
    arena.execute([&] { pool.step(targets[static_cast<size_t>(s)]); });
    peer.step(targets[static_cast<size_t>(s)].data());
    for (int i = 0; i < kEnvs; ++i) {
      h.bullet_min = std::min(h.bullet_min, double(pool.state().base_pos(i, 2)));
      h.mujoco_min = std::min(h.mujoco_min, peer.base_height(i));
    }
  }
  for (int i = 0; i < kEnvs; ++i) {
    h.bullet_final += pool.state().base_pos(i, 2) / double(kEnvs);
    h.mujoco_final += peer.base_height(i) / kEnvs;
  }
  if (pool.counters().unstable_resets > 0) h.bullet_min = 0;  // an engine reset hides a fall
  return h;
}
#endif

}  // namespace

nlohmann::json run_mujoco_bench(const MujocoBenchOptions& o) {
  if (o.envs < 1 || o.steps < 1 || o.rounds < 1)
    throw Error("bench mujoco: --envs, --steps and --rounds must be positive");
  if (!(o.wobble >= 0)) throw Error("bench mujoco: --wobble must be >= 0");
  if (o.solver_iterations < 0) throw Error("bench mujoco: --solver-iterations must be >= 1");
  if (o.contact_threshold && !(*o.contact_threshold >= 0))
    throw Error("bench mujoco: --contact-threshold must be >= 0 (m)");
  nlohmann::json j;
  j["robot"] = o.robot;
#ifndef OGMP_HAVE_MUJOCO
  j["skipped"] =
      "ogmp was built without MuJoCo: CMake found no libmujoco-dev (mujocoConfig.cmake) when it "
      "configured this "
      "build; install it (tools/bootstrap.sh installs it) and reconfigure";
  return j;
#else
  engine::SceneSpec scene = bench_scene(o.robot, "soccer_ball");
  if (o.solver_iterations > 0) scene.solver_iterations = o.solver_iterations;
  scene.contact_processing_threshold = o.contact_threshold;
  scene.contact_solver =
      engine::parse_contact_solver(o.contact_solver, "bench mujoco: --contact-solver");
  scene.shared_solver.reduction = o.contact_reduction;
  scene.shared_solver.warm_start = o.warm_start;
  if (o.warm_start > 0 && scene.contact_solver != engine::ContactSolverKind::kShared)
    throw Error(
        "bench mujoco: --warm-start needs --contact-solver ogmp (Bullet's solver keeps "
        "its own settings)");
  const std::filesystem::path mjcf = mujoco_model_path(o.robot);
  if (!std::filesystem::exists(mjcf)) {
    j["skipped"] =
        "no MuJoCo model for robot '" + o.robot + "': " + mjcf.string() + " does not exist";
    return j;
  }
  std::fprintf(stderr, "bench mujoco: building %d Bullet worlds and %d MuJoCo datas of %s ...\n",
               o.envs, o.envs, o.robot.c_str());
  engine::WorldPool pool(scene, o.envs, /*seed=*/1);
  MujocoPool peer(mjcf, pool.scene(), o.envs);
  const std::vector<RowArrayXXf> targets = wobble_targets(pool.robot(), o.envs, o.steps, o.wobble);
  tbb::task_arena arena(1);
  auto time_bullet = [&](int steps) {
    pool.reset_all();
    const auto t0 = std::chrono::steady_clock::now();
    arena.execute([&] {
      for (int s = 0; s < steps; ++s) pool.step(targets[static_cast<size_t>(s)]);
    });
    return seconds_since(t0);
  };
  auto time_mujoco = [&](int steps) {
    peer.reset_all();
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) peer.step(targets[static_cast<size_t>(s)].data());
    return seconds_since(t0);
  };
  time_bullet(std::max(1, o.steps / 5));  // warm-up: lazily built manifolds, MuJoCo's arenas
  time_mujoco(std::max(1, o.steps / 5));
  double bullet = 1e300, mujoco = 1e300;
  std::vector<double> loads;
  for (int r = 0; r < o.rounds; ++r) {
    std::fprintf(stderr, "bench mujoco: round %d/%d: Bullet pool x1 thread, MuJoCo x1 thread\n",
                 r + 1, o.rounds);
    loads.push_back(load_average_1min());
    bullet = std::min(bullet, time_bullet(o.steps));
    mujoco = std::min(mujoco, time_mujoco(o.steps));
  }
  double bullet_end = 0, mujoco_end = 0;  // mean base height after the last timed phase
  for (int i = 0; i < o.envs; ++i) {
    bullet_end += pool.state().base_pos(i, 2) / double(o.envs);
    mujoco_end += peer.base_height(i) / o.envs;
  }
  std::fprintf(stderr, "bench mujoco: stand check (8 envs, 10 s, both engines) ...\n");
  const Heights h = stand_check(scene, mjcf, o.wobble);
  const double nominal = pool.robot().nominal_height;
  const double stand_floor = 0.7 * nominal;  // a fallen robot's base is far below this

  const double substeps = double(o.envs) * o.steps * scene.decimation;
  j["object"] = "soccer_ball";
  j["envs"] = o.envs;
  j["steps"] = o.steps;
  j["rounds"] = o.rounds;
  j["wobble_rad"] = o.wobble;
  j["decimation"] = scene.decimation;
  j["physics_dt"] = scene.physics_dt;
  j["bullet_solver_iterations"] = scene.solver_iterations;
  j["bullet_contact_threshold"] =
      o.contact_threshold ? nlohmann::json(*o.contact_threshold) : nlohmann::json("default");
  j["bullet_contact_solver"] = engine::contact_solver_name(scene.contact_solver);
  j["mujoco_version"] = peer.facts().version;
  j["mjcf"] = mjcf.string();
  j["mjcf_robot_mass"] = peer.facts().robot_mass;
  j["bullet_us_per_substep_per_env"] = bullet * 1e6 / substeps;
  j["mujoco_us_per_substep_per_env"] = mujoco * 1e6 / substeps;
  j["ours_over_mujoco"] = bullet / mujoco;
  j["seconds"] = {{"bullet_pool_1_thread", bullet}, {"mujoco_1_thread", mujoco}};
  j["load_average_1min"] = loads;
  j["base_height"] = {{"nominal", nominal},
                      {"bullet_mean_after_timing", bullet_end},
                      {"mujoco_mean_after_timing", mujoco_end},
                      {"stand_check_seconds", 10.0},
                      {"bullet_min_10s", h.bullet_min},
                      {"mujoco_min_10s", h.mujoco_min},
                      {"bullet_mean_at_10s", h.bullet_final},
                      {"mujoco_mean_at_10s", h.mujoco_final},
                      {"stand_threshold", stand_floor}};
  j["both_stand"] = h.bullet_min > stand_floor && h.mujoco_min > stand_floor;
  j["unstable_resets"] = pool.counters().unstable_resets;
  j["bullet_contact_reduction"] = o.contact_reduction;
  j["bullet_warm_start"] = o.warm_start;
  // The ogmp solver's counters over every substep the timed pool ran (warm-up included).
  const engine::SharedSolverCounters c = engine::shared_solver_counters(pool);
  if (c.solves > 0) {
    const double solves = double(c.solves);
    j["pgs_residual_mean_m_per_s"] = c.residual_sum / solves;
    j["pgs_residual_max_m_per_s"] = c.residual_max;
    j["contact_points_per_solve"] = double(c.points_solved) / solves;
    j["contact_points_reduced_per_solve"] = double(c.points_reduced) / solves;
    j["warm_started_points_per_solve"] = double(c.warm_started) / solves;
  }
  return j;
#endif
}

void print_mujoco_bench(const nlohmann::json& j) {
  if (j.contains("skipped")) {
    std::printf("bench mujoco: %s: skipped: %s\n", j["robot"].get<std::string>().c_str(),
                j["skipped"].get<std::string>().c_str());
    return;
  }
  const nlohmann::json& h = j["base_height"];
  char title[256], stand[256];
  std::snprintf(title, sizeof title,
                "ogmp bench mujoco: %s + soccer ball, %d envs, %d steps x %d substeps (dt %.5f s), "
                "wobble %.2f rad, 1 thread each, best of %d",
                j["robot"].get<std::string>().c_str(), j["envs"].get<int>(), j["steps"].get<int>(),
                j["decimation"].get<int>(), j["physics_dt"].get<double>(),
                j["wobble_rad"].get<double>(), j["rounds"].get<int>());
  std::snprintf(stand, sizeof stand,
                "base height, 10 s stand check (nominal %.3f m): Bullet min %.3f, end %.3f; MuJoCo "
                "min %.3f, end %.3f -> %s",
                h["nominal"].get<double>(), h["bullet_min_10s"].get<double>(),
                h["bullet_mean_at_10s"].get<double>(), h["mujoco_min_10s"].get<double>(),
                h["mujoco_mean_at_10s"].get<double>(),
                j["both_stand"].get<bool>()
                    ? "both stand"
                    : "NOT BOTH STANDING: the comparison is not like for like");
  const nlohmann::json& threshold = j["bullet_contact_threshold"];
  char threshold_m[64] = "Bullet's default";
  if (!threshold.is_string())
    std::snprintf(threshold_m, sizeof threshold_m, "%g m", threshold.get<double>());
  const std::string levers =
      cat("Bullet: ", std::to_string(j["bullet_solver_iterations"].get<int>()),
          " solver iterations, contact processing threshold ", std::string(threshold_m),
          ", contact solver ", j.value("bullet_contact_solver", std::string("bullet")));
  BenchTable table(title);
  table
      .line(cat("MuJoCo ", j["mujoco_version"].get<std::string>(), ", ",
                j["mjcf"].get<std::string>()))
      .line(levers)
      .row("Bullet (WorldPool) us per substep per env",
           fixed(j["bullet_us_per_substep_per_env"], 2))
      .row("MuJoCo us per substep per env", fixed(j["mujoco_us_per_substep_per_env"], 2))
      .row("ours / MuJoCo", fixed(j["ours_over_mujoco"], 3), "target <= 1.2 (HECTOR 1.0)");
  if (j.contains("pgs_residual_mean_m_per_s")) {
    table.line(cat("ogmp solver: reduction ",
                   j["bullet_contact_reduction"].get<bool>() ? "on" : "off", ", warm start ",
                   fixed(j.value("bullet_warm_start", 0.0), 2), "; per solve ",
                   fixed(j["contact_points_per_solve"], 2), " points (",
                   fixed(j["contact_points_reduced_per_solve"], 2), " reduced, ",
                   fixed(j.value("warm_started_points_per_solve", 0.0), 2),
                   " warm started), last-iteration PGS residual mean ",
                   fixed(j["pgs_residual_mean_m_per_s"], 6), " m/s, max ",
                   fixed(j["pgs_residual_max_m_per_s"], 4)));
  }
  table.line(stand).print();
}

}  // namespace ogmp::bench
