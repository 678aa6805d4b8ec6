#include "bench/runs/all_bench.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/learner_settings.hpp"
#include "bench/runs/bench_table.hpp"
#include "bench/runs/engine_bench.hpp"
#include "bench/runs/load_average.hpp"
#include "bench/runs/mujoco_bench.hpp"
#include "bench/runs/ppo_bench.hpp"
#include "bench/runs/task_bench.hpp"
#include "common/error.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::bench {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Training iterations of soccer-kick with the Berkeley Humanoid as `ogmp train` builds them:
// the task's own config (policy, PPO, rollout length), `envs` envs, `threads` threads.
nlohmann::json run_end_to_end(const AllBenchOptions& f, int threads) {
  Config config = tasks::load_task_config("soccer-kick");
  config.set("robot=berkeley_humanoid", "bench all");
  config.set("env.num_envs=" + std::to_string(f.e2e_envs), "bench all");
  const rl::PpoConfig ppo = app::ppo_config_from(config);
  const rl::RunnerConfig rc = app::runner_config_from(config);
  std::unique_ptr<rl::VecEnv> env = tasks::make_env(config);
  const rl::EnvSpec& spec = env->spec();
  const rl::ActorCriticSpec model = app::policy_spec_from(config, spec.obs_dim, spec.action_dim);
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
  char title[256];
  std::snprintf(title, sizeof title,
                "bench all: end to end, %s with %s, %d envs x %d steps, %s policy, %d threads "
                "(last of %zu iterations)",
                j["task"].get<std::string>().c_str(), j["robot"].get<std::string>().c_str(),
                j["envs"].get<int>(), j["steps_per_env"].get<int>(),
                j["memory"].get<std::string>().c_str(), j["threads"].get<int>(),
                j["iterations"].size());
  const auto share = [&](const char* key) {
    return fixed(100 * l[key].get<double>() / total, 1) + " %";
  };
  std::string env_note = share("seconds_env");
  if (l.contains("seconds_physics")) {
    env_note += cat("   (physics ", fixed(l["seconds_physics"], 2), " s, oracle+obs+reward ",
                    fixed(l["seconds_task"], 2), " s)");
  }
  BenchTable(title)
      .row("iteration", fixed(total, 2) + " s")
      .row("env (physics+task)", fixed(l["seconds_env"], 2) + " s", env_note)
      .row("inference", fixed(l["seconds_inference"], 2) + " s", share("seconds_inference"))
      .row("learner (PPO update)", fixed(l["seconds_learner"], 2) + " s", share("seconds_learner"))
      .row("env steps/s", fixed(l["env_steps_per_s"], 0))
      .row("env steps/s per core", fixed(l["env_steps_per_s_per_core"], 0), "target >= 8000")
      .print();
}

}  // namespace

nlohmann::json run_all_bench(const AllBenchOptions& f) {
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
  return all;
}

}  // namespace ogmp::bench
