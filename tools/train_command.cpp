// `ogmp train`: train a policy on a task, checkpoint it, then evaluate it.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <csignal>

#include "common/dir_lock.hpp"
#include "common/error.hpp"
#include "common/stop_request.hpp"
#include "common/files.hpp"
#include "rl/checkpoint.hpp"
#include "rl/checkpoint_files.hpp"
#include "rl/policy.hpp"
#include "rl/runner.hpp"
#include "tasks/task_factory.hpp"
#include "tools/commands.hpp"
#include "tools/eval_report.hpp"
#include "tools/learner_settings.hpp"
#include "tools/metrics_log.hpp"
#include "tools/plots.hpp"
#include "tools/run_config.hpp"

namespace fs = std::filesystem;

namespace ogmp::tools {
namespace {

struct TrainFlags {
  std::string task = "reach-avoid";
  std::string out, config_file, resume, init_from;
  std::vector<std::string> sets;
  std::string envs, threads, iterations, seed, robot;
  bool task_given = false;  // --task was on the command line (its default cannot tell)
  bool no_eval = false;
};

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%d-%H%M%S", std::gmtime(&now));
  return buf;
}

std::string format_duration(double s) {
  const long long t = std::llround(std::max(0.0, s));
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof(buf), "%lldh%02lldm", t / 3600, (t / 60) % 60);
  else std::snprintf(buf, sizeof(buf), "%lldm%02llds", t / 60, t % 60);
  return buf;
}

// The task's success rate over the episode window; NaN for a task without one.
double success_or_nan(const rl::EnvSpec& spec, const rl::IterationLog& log) {
  const int k = spec.success_metric();
  return k < 0 ? std::nan("") : log.episode_metrics[static_cast<size_t>(k)];
}

// A run that starts from another run's latest checkpoint (fine-tuning with a changed setting):
// the source run's config, then --config and --set, then --iterations and --threads. Whatever
// decides the checkpoint's shapes and streams (task, robot, env count, seed) stays the source's.
Config init_from_config(const TrainFlags& f) {
  if (!f.envs.empty() || !f.seed.empty() || !f.robot.empty() || f.task_given) {
    throw Error("--init-from keeps the source run's task, robot, env count and seed; change other keys with --set");
  }
  Config config = load_run_config(f.init_from);
  const Config source = config;
  if (!f.config_file.empty()) config.overlay_file(f.config_file);
  for (const std::string& s : f.sets) config.set(s);
  auto text = [](const Config& c, const char* key) {
    std::ostringstream out;
    out << c.table().at_path(key);
    return out.str();
  };
  for (const char* key : {"task", "robot", "env.num_envs", "train.seed"}) {
    if (source.has(key) && text(config, key) != text(source, key)) {
      throw Error(std::string("--init-from ") + f.init_from + ": '" + key + "' must stay the source run's (" +
                  text(source, key) + "); the checkpoint's shapes and random streams depend on it");
    }
  }
  config.set("train.init_from=\"" + f.init_from + "\"", "--init-from " + f.init_from);
  if (!f.iterations.empty()) config.set("train.iterations=" + f.iterations, "--iterations " + f.iterations);
  if (!f.threads.empty()) config.set("train.threads=" + f.threads, "--threads " + f.threads);
  return config;
}

// A checkpoint resumed into a run must be that run's: the config it was written with must be the
// run's (only the iteration count and thread count may change between sittings), and its
// iteration must lie within the run.
void check_checkpoint_belongs(const fs::path& ckpt, const Config& run_config, const fs::path& run_dir) {
  const rl::Checkpoint ck = rl::Checkpoint::read(ckpt);
  if (ck.has("config")) {
    // On the current defaults, as the run's own config.toml is read (keys added since it was
    // written take their defaults in both).
    Config stored = tasks::load_task_config(run_config.string("task"));
    stored.overlay_string(ck.get("config"), "checkpoint " + ckpt.string());
    Config expected = run_config;
    for (const char* key : {"train.iterations=0", "train.threads=0"}) {
      stored.set(key, "ignored");
      expected.set(key, "ignored");
    }
    if (stored.to_toml() != expected.to_toml()) {
      throw Error("checkpoint '" + ckpt.string() + "' was written with another configuration than the run in '" +
                  run_dir.string() + "' (config.toml); resume only a run's own checkpoints, or start a new run from it with --init-from");
    }
  }
  Eigen::Matrix<long long, 3, 1> counters;
  ck.get_array("counters", counters);
  const long long iteration = counters[2];
  if (iteration < 0 || iteration > run_config.integer("train.iterations") + 1000000000LL || iteration > (1LL << 30)) {
    throw Error("checkpoint '" + ckpt.string() + "' claims iteration " + std::to_string(iteration) + ", which no run reaches");
  }
}

void train(const TrainFlags& f) {
  Config config;
  fs::path run_dir;
  const bool resuming = !f.resume.empty();
  if (resuming && !f.init_from.empty()) {
    throw Error("--init-from starts a new run and --resume continues one; pass only one");
  }
  if (resuming) {
    if (f.task_given || !f.config_file.empty() || !f.sets.empty() || !f.envs.empty() || !f.seed.empty() ||
        !f.robot.empty()) {
      throw Error("--resume continues a run exactly as configured; only --iterations and --threads may change");
    }
    run_dir = f.resume;
    config = load_run_config(f.resume);
    if (!f.iterations.empty()) config.set("train.iterations=" + f.iterations, "--iterations " + f.iterations);
    if (!f.threads.empty()) config.set("train.threads=" + f.threads, "--threads " + f.threads);
  } else if (!f.init_from.empty()) {
    config = init_from_config(f);
  } else {
    ConfigSources src;
    src.task = f.task;
    src.config_file = f.config_file;
    src.sets = f.sets;
    auto shortcut = [&](const std::string& key, const std::string& flag, const std::string& value) {
      if (value.empty()) return;
      src.shortcuts.emplace_back(key, flag + " " + value);
      src.shortcut_values.push_back(value);
    };
    shortcut("robot", "--robot", f.robot);
    shortcut("env.num_envs", "--envs", f.envs);
    shortcut("train.threads", "--threads", f.threads);
    shortcut("train.iterations", "--iterations", f.iterations);
    shortcut("train.seed", "--seed", f.seed);
    config = resolve_config(src);
    if (!config.string("train.init_from").empty()) {
      throw Error("train.init_from is recorded by --init-from; pass --init-from " + config.string("train.init_from") +
                  " to start from that run");
    }
  }

  // Validate everything before anything is written.
  const TrainSettings ts = train_settings_from(config);
  const rl::PpoConfig ppo = ppo_config_from(config);
  const rl::RunnerConfig rc = runner_config_from(config);
  const EvalRequest eval{static_cast<int>(config.integer("eval.episodes", 1, 1 << 20)),
                         static_cast<uint64_t>(config.integer("eval.seed", 0))};
  const int threads = ts.threads > 0 ? ts.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  std::unique_ptr<rl::VecEnv> env = tasks::make_env(config);
  const rl::EnvSpec& spec = env->spec();
  const rl::ActorCriticSpec model = policy_spec_from(config, spec.obs_dim, spec.action_dim);
  const std::string task = config.string("task");

  rl::Runner runner(*env, model, ppo, rc);
  std::unique_ptr<DirLock> lock;
  if (resuming) {
    lock = std::make_unique<DirLock>(run_dir, "resume");
    if (!rl::find_intact_checkpoint(run_dir)) {
      // Killed before its first checkpoint: nothing was learned that could be kept.
      std::printf("%s has no checkpoint yet: starting it again from iteration 0 with its config.toml\n", run_dir.string().c_str());
    } else {
      const fs::path ckpt = rl::latest_checkpoint(run_dir);
      check_checkpoint_belongs(ckpt, config, run_dir);
      runner.load(ckpt);
      std::printf("Resuming %s at iteration %d\n", run_dir.string().c_str(), runner.iteration());
    }
  } else if (!f.init_from.empty()) {
    runner.load(rl::latest_checkpoint(f.init_from));
    if (runner.iteration() >= ts.iterations) {
      throw Error("--init-from " + f.init_from + ": that run is at iteration " + std::to_string(runner.iteration()) +
                  " already; pass --iterations above it");
    }
    std::printf("Starting from %s at iteration %d (%lld env steps)\n", f.init_from.c_str(), runner.iteration(),
                runner.env_steps());
  }
  if (!resuming) {
    const std::string name = config.has("robot") ? task + "-" + config.string("robot") : task;
    run_dir = f.out.empty() ? fs::path("runs") / name / timestamp() : fs::path(f.out);
    if (fs::exists(run_dir / "config.toml")) {
      throw Error("'" + run_dir.string() + "' already holds a run; pass --resume " + run_dir.string() +
                  " to continue it or choose another --out");
    }
    fs::create_directories(run_dir / "checkpoints");
    lock = std::make_unique<DirLock>(run_dir, "train in");
    write_file_atomic(run_dir / "config.toml", config.to_toml());
  }
  const std::string config_toml = config.to_toml();

  MetricsLog metrics(run_dir / "metrics.csv", spec, resuming ? runner.iteration() : -1);
  install_stop_request_handlers();
  if (metrics.dropped_rows() > 0) {
    std::printf("metrics.csv: dropped %d rows past the checkpoint's iteration %d (they are trained again)\n",
                metrics.dropped_rows(), runner.iteration());
  }
  const std::string what = config.has("robot") ? task + " with " + config.string("robot") : task;
  std::printf("Training %s: %d envs x %d steps per iteration, %d iterations, %d threads, seed %llu -> %s\n",
              what.c_str(), spec.num_envs, rc.steps_per_env, ts.iterations, threads,
              static_cast<unsigned long long>(rc.seed), run_dir.string().c_str());
  std::fflush(stdout);

  const auto t_start = std::chrono::steady_clock::now();
  const int first = runner.iteration();
  while (runner.iteration() < ts.iterations) {
    const rl::IterationLog log = runner.iterate();
    metrics.append(log);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    const double eta = elapsed / (log.iteration - first) * (ts.iterations - log.iteration);
    std::printf(
        "[%*d/%d] %8.0f steps/s | return %8.3f | length %6.1f | success %5.1f%% | lr %.2e | kl %.4f | "
        "physics %.2fs task %.2fs infer %.2fs learn %.2fs | ETA %s\n",
        static_cast<int>(std::to_string(ts.iterations).size()), log.iteration, ts.iterations, log.steps_per_s,
        log.mean_return, log.mean_length, 100.0 * success_or_nan(spec, log), log.update.learning_rate,
        log.update.mean.kl, log.seconds_physics, log.seconds_task, log.seconds_inference, log.seconds_learner,
        format_duration(eta).c_str());
    std::fflush(stdout);
    if (log.iteration % ts.checkpoint_every == 0 || log.iteration == ts.iterations) {
      const fs::path ckpt = rl::iteration_checkpoint(run_dir, log.iteration);
      runner.save(ckpt, config_toml);
      rl::publish_latest(run_dir, ckpt);
    }
    if (const int sig = stop_requested()) {
      // SIGINT/SIGTERM: keep this iteration, then stop with a non-zero status.
      const fs::path ckpt = rl::iteration_checkpoint(run_dir, log.iteration);
      if (!fs::exists(ckpt)) {
        runner.save(ckpt, config_toml);
        rl::publish_latest(run_dir, ckpt);
      }
      throw Error(std::string(sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)") + " after iteration " +
                  std::to_string(log.iteration) + ": checkpoint " + ckpt.string() + " written; continue with ogmp train --resume " +
                  run_dir.string());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::printf("Trained %d iterations (%lld env steps) in %s\n", runner.iteration() - first, runner.env_steps(),
              format_duration(seconds).c_str());

  write_learning_curves(run_dir);
  if (f.no_eval) return;
  rl::Policy policy(rl::latest_checkpoint(run_dir));
  const rl::EvalResult r = run_evaluation(config, policy, eval, run_dir / "plots");
  print_eval_table(r, task, eval.seed);
  const nlohmann::json j = eval_json(r, task, eval.seed);
  write_file_atomic(run_dir / "eval.json", j.dump(2) + "\n");
  std::printf("\nWrote %s, learning_curves.svg and plots/\n", (run_dir / "eval.json").string().c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto flags = std::make_shared<TrainFlags>();
  CLI::App* cmd = app.add_subcommand("train", "Train a policy on a task, then evaluate it");
  CLI::Option* task = cmd->add_option("--task", flags->task, "Task to train (its defaults: assets/tasks/<task>.toml)")
                          ->capture_default_str();
  cmd->add_option("--robot", flags->robot, "Robot for a loco-manipulation task (robot): hector_v1, berkeley_humanoid, unitree_g1, unitree_h1");
  cmd->add_option("--envs", flags->envs, "Parallel environments (env.num_envs)");
  cmd->add_option("--threads", flags->threads, "Worker threads, 0 = all cores (train.threads)");
  cmd->add_option("--iterations", flags->iterations, "PPO iterations (train.iterations)");
  cmd->add_option("--seed", flags->seed, "Random seed (train.seed)");
  cmd->add_option("--out", flags->out, "Run directory (default runs/<task>/<UTC time>)");
  cmd->add_option("--config", flags->config_file, "TOML file overriding the task defaults");
  cmd->add_option("--set", flags->sets, "Override one key, e.g. --set ppo.learning_rate=3e-4 (repeatable)");
  cmd->add_option("--resume", flags->resume, "Continue the run in this directory from its latest checkpoint");
  cmd->add_option("--init-from", flags->init_from,
                  "Start a new run (--out) from this run's latest checkpoint, with its config and your --set changes");
  cmd->add_flag("--no-eval", flags->no_eval, "Skip the evaluation after training");
  cmd->callback([flags, task] {
    flags->task_given = task->count() > 0;
    train(*flags);
  });
}

}  // namespace ogmp::tools
