#include "bench/runs/all_bench.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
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
#include "rl/onednn_gemm.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::bench {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The learner-products variants of the end-to-end section: `list` (comma-separated: eigen,
// onednn-fp32, onednn-bf16), or empty for every one this build and CPU runs.
std::vector<std::string> e2e_variants(const std::string& list) {
  std::vector<std::string> out;
  if (list.empty()) {
    out.push_back("eigen");
    if (rl::onednn_built()) out.push_back("onednn-fp32");
    if (rl::onednn_built() && rl::onednn_native_bf16()) out.push_back("onednn-bf16");
    return out;
  }
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t end = std::min(list.find(',', begin), list.size());
    const std::string name = list.substr(begin, end - begin);
    if (name != "eigen" && name != "onednn-fp32" && name != "onednn-bf16") {
      throw Error("bench all: unknown --e2e-products entry '" + name +
                  "' (expected eigen, onednn-fp32 or onednn-bf16)");
    }
    out.push_back(name);
    begin = end + 1;
  }
  return out;
}

// One variant's training setup, built as `ogmp train` builds it.
struct EndToEndRun {
  std::string products;
  std::unique_ptr<rl::VecEnv> env;
  std::unique_ptr<rl::Runner> runner;
  const tasks::LocoManipulationEnv* loco = nullptr;
  int steps_per_env = 0;
  std::string memory, contact_solver;
  nlohmann::json iterations = nlohmann::json::array();
};

// Training iterations of soccer-kick with the Berkeley Humanoid as `ogmp train` builds them:
// the task's own config (policy, PPO, rollout length), `envs` envs, `threads` threads, once per
// learner-products variant, the variants' iterations interleaved so that all see the same load.
nlohmann::json run_end_to_end(const AllBenchOptions& f, int threads) {
  std::vector<EndToEndRun> runs;
  for (const std::string& products : e2e_variants(f.e2e_products)) {
    Config config = tasks::load_task_config("soccer-kick");
    config.set("robot=berkeley_humanoid", "bench all");
    config.set("env.num_envs=" + std::to_string(f.e2e_envs), "bench all");
    config.set(std::string("learner.gemm=") + (products == "eigen" ? "eigen" : "onednn"),
               "bench all");
    config.set(std::string("learner.precision=") + (products == "onednn-bf16" ? "bf16" : "fp32"),
               "bench all");
    for (const std::string& assignment : f.e2e_set) config.set(assignment, "--e2e-set");
    const rl::PpoConfig ppo = app::ppo_config_from(config);
    const rl::RunnerConfig rc = app::runner_config_from(config);
    EndToEndRun run;
    run.products = products;
    run.env = tasks::make_env(config);
    const rl::EnvSpec& spec = run.env->spec();
    const rl::ActorCriticSpec model = app::policy_spec_from(config, spec.obs_dim, spec.action_dim);
    run.runner = std::make_unique<rl::Runner>(*run.env, model, ppo, rc);
    run.loco = dynamic_cast<const tasks::LocoManipulationEnv*>(run.env.get());
    run.steps_per_env = rc.steps_per_env;
    run.memory = config.string("policy.memory");
    run.contact_solver = config.string("env.contact_solver");
    runs.push_back(std::move(run));
  }
  const rl::EnvSpec& spec = runs.front().env->spec();
  for (int it = 0; it < f.e2e_iterations; ++it) {
    for (EndToEndRun& run : runs) {
      std::fprintf(stderr, "bench all: end to end (%s): iteration %d/%d (%d envs x %d steps)\n",
                   run.products.c_str(), it + 1, f.e2e_iterations, spec.num_envs,
                   run.steps_per_env);
      const double physics0 = run.loco ? run.loco->physics_seconds() : 0,
                   task0 = run.loco ? run.loco->task_seconds() : 0;
      const double load = load_average_1min();
      const rl::IterationLog log = run.runner->iterate();
      nlohmann::json l;
      l["env_steps"] = static_cast<double>(spec.num_envs) * run.steps_per_env;
      l["seconds_total"] = log.seconds_total;
      l["seconds_env"] = log.seconds_env;
      l["seconds_inference"] = log.seconds_inference;
      l["seconds_learner"] = log.seconds_learner;
      if (run.loco) {
        l["seconds_physics"] = run.loco->physics_seconds() - physics0;  // inside seconds_env
        l["seconds_task"] =
            run.loco->task_seconds() - task0;  // oracle + obs + reward, inside seconds_env
      }
      l["learner_share"] = log.seconds_learner / log.seconds_total;
      l["env_steps_per_s"] = log.steps_per_s;
      l["env_steps_per_s_per_core"] = log.steps_per_s / threads;
      l["load_average_1min"] = load;
      run.iterations.push_back(l);
    }
  }
  nlohmann::json j;
  j["task"] = "soccer-kick";
  j["robot"] = "berkeley_humanoid";
  j["envs"] = spec.num_envs;
  j["steps_per_env"] = runs.front().steps_per_env;
  j["threads"] = threads;
  j["memory"] = runs.front().memory;
  j["contact_solver"] = runs.front().contact_solver;
  j["overrides"] = f.e2e_set;
  nlohmann::json variants = nlohmann::json::array();
  for (const EndToEndRun& run : runs) {
    nlohmann::json v;
    v["products"] = run.products;
    v["iterations"] = run.iterations;
    v["last"] = run.iterations.back();  // the first iteration also pays first-touch page faults
    variants.push_back(v);
  }
  // The first variant's figures also at the top level, where they have always been.
  j["products"] = runs.front().products;
  j["iterations"] = runs.front().iterations;
  j["last"] = runs.front().iterations.back();
  j["variants"] = variants;
  return j;
}

void print_end_to_end(const nlohmann::json& j) {
  for (const nlohmann::json& v : j["variants"]) {
    const nlohmann::json& l = v["last"];
    const double total = l["seconds_total"].get<double>();
    char title[320];
    std::snprintf(
        title, sizeof title,
        "bench all: end to end, %s with %s, %d envs x %d steps, %s policy, %s contact "
        "solver, learner products %s, %d threads (last of %zu iterations)",
        j["task"].get<std::string>().c_str(), j["robot"].get<std::string>().c_str(),
        j["envs"].get<int>(), j["steps_per_env"].get<int>(), j["memory"].get<std::string>().c_str(),
        j["contact_solver"].get<std::string>().c_str(), v["products"].get<std::string>().c_str(),
        j["threads"].get<int>(), v["iterations"].size());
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
        .row("learner (PPO update)", fixed(l["seconds_learner"], 2) + " s",
             share("seconds_learner") + "   target <= 25 %")
        .row("env steps/s", fixed(l["env_steps_per_s"], 0))
        .row("env steps/s per core", fixed(l["env_steps_per_s_per_core"], 0), "target >= 10000")
        .print();
  }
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

  const auto wanted = [&f](const char* section) {
    return f.sections.empty() ||
           std::find(f.sections.begin(), f.sections.end(), section) != f.sections.end();
  };
  for (const std::string& s : f.sections) {
    if (s != "engine" && s != "task" && s != "ppo" && s != "mujoco" && s != "end_to_end") {
      throw Error("bench all: unknown --sections entry '" + s +
                  "' (expected engine, task, ppo, mujoco or end_to_end)");
    }
  }

  nlohmann::json engine = nlohmann::json::array();
  for (const std::string& robot : wanted("engine") ? f.robots : std::vector<std::string>{}) {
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
  if (wanted("engine")) all["engine"] = engine;

  if (wanted("task")) {
    TaskBenchOptions t;
    t.envs = f.task_envs;
    t.steps = f.task_steps;
    t.threads = threads;
    all["task"] = run_task_bench(t);
    all["task"]["load_average_1min"] = load_average_1min();
    print_task_bench(all["task"]);
  }

  if (wanted("ppo")) {
    PpoBenchOptions p;
    p.envs = f.ppo_envs;
    p.steps = f.ppo_steps;
    p.rounds = f.ppo_rounds;
    p.threads = threads;
    all["ppo"] = run_ppo_bench(p);
    all["ppo"]["load_average_1min"] = load_average_1min();
    print_ppo_bench(all["ppo"]);
  }

  if (wanted("mujoco")) {
    MujocoBenchOptions m;
    m.envs = f.mujoco_envs;
    m.steps = f.mujoco_steps;
    m.rounds = f.mujoco_rounds;
    all["mujoco"] = run_mujoco_bench(m);
    print_mujoco_bench(all["mujoco"]);
  }

  if (wanted("end_to_end")) {
    all["end_to_end"] = run_end_to_end(f, threads);
    print_end_to_end(all["end_to_end"]);
  }

  all["seconds"] = seconds_since(t0);
  all["load_average_1min_end"] = load_average_1min();
  std::printf("bench all: %.0f s, load average %.2f -> %.2f\n", all["seconds"].get<double>(),
              all["load_average_1min_start"].get<double>(),
              all["load_average_1min_end"].get<double>());
  return all;
}

}  // namespace ogmp::bench
