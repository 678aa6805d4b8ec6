#include "app/trainer.hpp"

#include <tbb/info.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "app/run_config.hpp"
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
    // Read as the run's own config.toml is read: keys added since it was written take their
    // defaults in both, or the value runs ran with before a default changed (earlier_defaults).
    Config stored = load_stored_config(ck.get("config"), "checkpoint " + ckpt.string());
    Config expected = run_config;
    for (const char* key : {"train.iterations=0", "train.threads=0", "train.rank_timeout_s=1"}) {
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

Trainer::Trainer(RunSetup setup, Communicator* comm)
    : comm_(comm != nullptr ? comm : &single_), setup_(std::move(setup)) {
  // Rank 0's run directory on every rank (a default one is named by the clock).
  std::string dir = setup_.dir.string();
  comm_->broadcast(dir);
  setup_.dir = dir;
  const Config& config = setup_.config;
  settings_ = train_settings_from(config);
  ppo_ = ppo_config_from(config);
  runner_config_ = runner_config_from(config);
  eval_ = eval_request_from(config);
  threads_ = settings_.threads > 0 ? settings_.threads : tbb::info::default_concurrency();
  parallelism_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       static_cast<size_t>(threads_));
  if (comm_->size() == 1) {
    env_ = tasks::make_env(config);
  } else {
    const int total = static_cast<int>(config.integer("env.num_envs"));
    const rl::EnvBlocks share = rl::EnvBlocks::rank_share(total, runner_config_.inference_chunk,
                                                          comm_->rank(), comm_->size());
    if (share.local_envs < 1) {
      throw Error("env.num_envs = " + std::to_string(total) + " leaves rank " +
                  std::to_string(comm_->rank()) + " of " + std::to_string(comm_->size()) +
                  " without envs: a rank holds whole blocks of " +
                  std::to_string(runner_config_.inference_chunk) + " envs, so use at least " +
                  std::to_string(runner_config_.inference_chunk * (comm_->size() - 1) + 1));
    }
    env_ = tasks::make_env(config, share.local_envs, share.first_env);
  }
  const rl::ActorCriticSpec model =
      policy_spec_from(config, env_->spec().obs_dim, env_->spec().action_dim);
  runner_ = std::make_unique<rl::Runner>(*env_, model, ppo_, runner_config_, comm_);
  // Rank 0 finds and checks the checkpoint; every rank loads it (rl::Runner::load).
  std::string ckpt;
  if (setup_.start == RunStart::kResume) {
    if (writes()) {
      lock_ = std::make_unique<DirLock>(setup_.dir, "resume");
      // Killed before its first checkpoint: nothing was learned that could be kept.
      if (rl::find_intact_checkpoint(setup_.dir)) {
        ckpt = rl::latest_checkpoint(setup_.dir).string();
        check_checkpoint_belongs(ckpt, config, setup_.dir);
      } else if (const auto damaged = rl::damaged_checkpoints(setup_.dir); !damaged.empty()) {
        // Checkpoints exist but none reads: starting again would drop metrics.csv's rows and
        // overwrite the files someone may still recover, so stop and say what is wrong.
        std::string list;
        for (const std::string& d : damaged) list += "\n  " + d;
        throw Error("--resume " + setup_.dir.string() + ": none of its " +
                    std::to_string(damaged.size()) + " checkpoint file(s) is intact:" + list +
                    "\nRestore an intact copy into " + (setup_.dir / "checkpoints").string() +
                    ", or remove that directory to train the run again from iteration 0");
      }
    }
    comm_->broadcast(ckpt);
    restarted_ = ckpt.empty();
    if (!restarted_) resume_warning_ = runner_->load(ckpt);
  } else if (setup_.start == RunStart::kInitFrom) {
    if (writes()) ckpt = rl::latest_checkpoint(setup_.source).string();
    comm_->broadcast(ckpt);
    resume_warning_ = runner_->load(ckpt);
    if (runner_->iteration() >= settings_.iterations) {
      throw Error("--init-from " + setup_.source.string() + ": that run is at iteration " +
                  std::to_string(runner_->iteration()) + " already; pass --iterations above it");
    }
  }
}

int Trainer::open_run_directory() {
  if (!writes()) {  // another rank: nothing to write
    install_stop_request_handlers();
    opened_ = true;
    return 0;
  }
  const bool resuming = setup_.start == RunStart::kResume;
  if (!resuming) lock_ = create_run_directory(setup_.dir, setup_.config);
  metrics_ = std::make_unique<MetricsLog>(setup_.dir / "metrics.csv", env_->spec(),
                                          resuming ? runner_->iteration() : -1);
  install_stop_request_handlers();
  opened_ = true;
  return metrics_->dropped_rows();
}

// A stop signal any rank received (mpirun and Slurm signal every rank, not all at once): all
// ranks stop after the same iteration.
int Trainer::stop_signal() {
  int sig = stop_requested();
  if (comm_->size() == 1) return sig;
  for (const std::string& s :
       comm_->all_gather(std::string(reinterpret_cast<const char*>(&sig), sizeof(sig)))) {
    int theirs = 0;
    std::memcpy(&theirs, s.data(), sizeof(theirs));
    if (sig == 0) sig = theirs;
  }
  return sig;
}

Trainer::Summary Trainer::train(const std::function<void(const Progress&)>& on_iteration) {
  if (!opened_) throw Error("Trainer::train: open_run_directory() first");
  const std::string config_toml = setup_.config.to_toml();
  const auto t_start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  };
  const int first = runner_->iteration();
  while (runner_->iteration() < settings_.iterations) {
    const rl::IterationLog log = runner_->iterate();
    if (metrics_) metrics_->append(log);
    if (on_iteration && writes()) on_iteration({log, first, settings_.iterations, elapsed()});
    const fs::path ckpt = rl::iteration_checkpoint(setup_.dir, log.iteration);
    // Saving is collective (rank 0 gathers the ranks' envs and writes).
    const bool due =
        checkpoint_due(log.iteration, settings_.checkpoint_every, settings_.iterations);
    if (due) {
      runner_->save(ckpt, config_toml);
      if (writes()) rl::publish_latest(setup_.dir, ckpt);
    }
    if (const int sig = stop_signal()) {
      // SIGINT/SIGTERM: keep this iteration, then stop with a non-zero status.
      if (!due) {
        runner_->save(ckpt, config_toml);
        if (writes()) rl::publish_latest(setup_.dir, ckpt);
      }
      throw Error(std::string(sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)") +
                  " after iteration " + std::to_string(log.iteration) + ": checkpoint " +
                  ckpt.string() + " written; continue with ogmp train --resume " +
                  setup_.dir.string());
    }
  }
  Summary done{runner_->iteration() - first, runner_->env_steps(), elapsed(), {}};
  if (comm_->size() > 1) {
    const long long mine = comm_->bytes_sent();
    for (const std::string& s :
         comm_->all_gather(std::string(reinterpret_cast<const char*>(&mine), sizeof(mine)))) {
      long long theirs = 0;
      std::memcpy(&theirs, s.data(), sizeof(theirs));
      done.rank_bytes_sent.push_back(theirs);
    }
  }
  return done;
}

}  // namespace ogmp::app
