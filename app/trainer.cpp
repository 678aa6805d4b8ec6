#include "app/trainer.hpp"

#include <chrono>
#include <cstdio>

#include <tbb/info.h>

#include "common/error.hpp"
#include "rl/policy.hpp"
#include "tasks/task_factory.hpp"

namespace fs = std::filesystem;

namespace ogmp::app {

bool checkpoint_due(int iteration, int every, int last_iteration) {
  return iteration % every == 0 || iteration == last_iteration;
}

std::string checkpoint_name(int iteration) {
  char name[32];
  std::snprintf(name, sizeof(name), "iter_%06d.ckpt", iteration);
  return name;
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
  const rl::ActorCriticSpec model = policy_spec_from(config, env_->spec().obs_dim, env_->spec().action_dim);
  runner_ = std::make_unique<rl::Runner>(*env_, model, ppo_, runner_config_);
  if (setup_.start == RunStart::kResume) {
    runner_->load(rl::latest_checkpoint(setup_.dir));
  } else if (setup_.start == RunStart::kInitFrom) {
    runner_->load(rl::latest_checkpoint(setup_.source));
    if (runner_->iteration() >= settings_.iterations) {
      throw Error("--init-from " + setup_.source.string() + ": that run is at iteration " +
                  std::to_string(runner_->iteration()) + " already; pass --iterations above it");
    }
  }
}

int Trainer::open_run_directory() {
  const bool resuming = setup_.start == RunStart::kResume;
  if (!resuming) create_run_directory(setup_.dir, setup_.config);
  metrics_ = std::make_unique<MetricsLog>(setup_.dir / "metrics.csv", env_->spec(), resuming ? runner_->iteration() : -1);
  return metrics_->dropped_rows();
}

Trainer::Summary Trainer::train(const std::function<void(const Progress&)>& on_iteration) {
  if (!metrics_) throw Error("Trainer::train: open_run_directory() first");
  const std::string config_toml = setup_.config.to_toml();
  const fs::path checkpoints = setup_.dir / "checkpoints";
  const auto t_start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(); };
  const int first = runner_->iteration();
  while (runner_->iteration() < settings_.iterations) {
    const rl::IterationLog log = runner_->iterate();
    metrics_->append(log);
    if (on_iteration) on_iteration({log, first, settings_.iterations, elapsed()});
    if (checkpoint_due(log.iteration, settings_.checkpoint_every, settings_.iterations)) {
      const std::string name = checkpoint_name(log.iteration);
      runner_->save(checkpoints / name, config_toml);
      fs::copy_file(checkpoints / name, checkpoints / "latest.ckpt", fs::copy_options::overwrite_existing);
    }
  }
  return {runner_->iteration() - first, runner_->env_steps(), elapsed()};
}

}  // namespace ogmp::app
