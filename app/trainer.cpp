#include "app/trainer.hpp"

#include <tbb/info.h>

#include <chrono>
#include <csignal>
#include <cstdio>

#include "common/error.hpp"
#include "common/stop_request.hpp"
#include "rl/checkpoint.hpp"
#include "rl/checkpoint_files.hpp"
#include "rl/policy.hpp"
#include "tasks/task_factory.hpp"

namespace fs = std::filesystem;

namespace ogmp::app {

bool checkpoint_due(int iteration, int every, int last_iteration) {
  return iteration % every == 0 || iteration == last_iteration;
}

void check_checkpoint_belongs(const fs::path& ckpt, const Config& run_config,
                              const fs::path& run_dir) {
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
      throw Error("checkpoint '" + ckpt.string() +
                  "' was written with another configuration than the run in '" + run_dir.string() +
                  "' (config.toml); resume only a run's own checkpoints, or start a new run from "
                  "it with --init-from");
    }
  }
  Eigen::Matrix<long long, 3, 1> counters;
  ck.get_array("counters", counters);
  const long long iteration = counters[2];
  if (iteration < 0 || iteration > run_config.integer("train.iterations") + 1000000000LL ||
      iteration > (1LL << 30)) {
    throw Error("checkpoint '" + ckpt.string() + "' claims iteration " + std::to_string(iteration) +
                ", which no run reaches");
  }
}

Trainer::Trainer(RunSetup setup) : setup_(std::move(setup)) {
  const Config& config = setup_.config;
  settings_ = train_settings_from(config);
  ppo_ = ppo_config_from(config);
  runner_config_ = runner_config_from(config);
  eval_ = eval_request_from(config);
  threads_ = settings_.threads > 0 ? settings_.threads : tbb::info::default_concurrency();
  parallelism_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       static_cast<size_t>(threads_));
  env_ = tasks::make_env(config);
  const rl::ActorCriticSpec model =
      policy_spec_from(config, env_->spec().obs_dim, env_->spec().action_dim);
  runner_ = std::make_unique<rl::Runner>(*env_, model, ppo_, runner_config_);
  if (setup_.start == RunStart::kResume) {
    lock_ = std::make_unique<DirLock>(setup_.dir, "resume");
    if (!rl::find_intact_checkpoint(setup_.dir)) {
      restarted_ =
          true;  // killed before its first checkpoint: nothing was learned that could be kept
    } else {
      const fs::path ckpt = rl::latest_checkpoint(setup_.dir);
      check_checkpoint_belongs(ckpt, config, setup_.dir);
      resume_warning_ = runner_->load(ckpt);
    }
  } else if (setup_.start == RunStart::kInitFrom) {
    resume_warning_ = runner_->load(rl::latest_checkpoint(setup_.source));
    if (runner_->iteration() >= settings_.iterations) {
      throw Error("--init-from " + setup_.source.string() + ": that run is at iteration " +
                  std::to_string(runner_->iteration()) + " already; pass --iterations above it");
    }
  }
}

int Trainer::open_run_directory() {
  const bool resuming = setup_.start == RunStart::kResume;
  if (!resuming) lock_ = create_run_directory(setup_.dir, setup_.config);
  metrics_ = std::make_unique<MetricsLog>(setup_.dir / "metrics.csv", env_->spec(),
                                          resuming ? runner_->iteration() : -1);
  install_stop_request_handlers();
  return metrics_->dropped_rows();
}

Trainer::Summary Trainer::train(const std::function<void(const Progress&)>& on_iteration) {
  if (!metrics_) throw Error("Trainer::train: open_run_directory() first");
  const std::string config_toml = setup_.config.to_toml();
  const auto t_start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  };
  const int first = runner_->iteration();
  while (runner_->iteration() < settings_.iterations) {
    const rl::IterationLog log = runner_->iterate();
    metrics_->append(log);
    if (on_iteration) on_iteration({log, first, settings_.iterations, elapsed()});
    if (checkpoint_due(log.iteration, settings_.checkpoint_every, settings_.iterations)) {
      const fs::path ckpt = rl::iteration_checkpoint(setup_.dir, log.iteration);
      runner_->save(ckpt, config_toml);
      rl::publish_latest(setup_.dir, ckpt);
    }
    if (const int sig = stop_requested()) {
      // SIGINT/SIGTERM: keep this iteration, then stop with a non-zero status.
      const fs::path ckpt = rl::iteration_checkpoint(setup_.dir, log.iteration);
      if (!fs::exists(ckpt)) {
        runner_->save(ckpt, config_toml);
        rl::publish_latest(setup_.dir, ckpt);
      }
      throw Error(std::string(sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)") +
                  " after iteration " + std::to_string(log.iteration) + ": checkpoint " +
                  ckpt.string() + " written; continue with ogmp train --resume " +
                  setup_.dir.string());
    }
  }
  return {runner_->iteration() - first, runner_->env_steps(), elapsed()};
}

}  // namespace ogmp::app
