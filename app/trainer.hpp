#pragma once
// The training loop of a run: builds the task's envs and the learner from the resolved config,
// continues from a checkpoint where the run resumes or starts from another run, then iterates
// PPO, appends each iteration to metrics.csv and writes checkpoints at the configured cadence.
// It prints nothing: the caller reports progress from the on_iteration callback.
#include <tbb/global_control.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/eval_report.hpp"
#include "app/learner_settings.hpp"
#include "app/metrics_log.hpp"
#include "app/run_directory.hpp"
#include "common/communicator.hpp"
#include "common/dir_lock.hpp"
#include "rl/runner.hpp"

namespace ogmp::app {

// iter_NNNNNN.ckpt every `every` iterations and at the last one (and on SIGINT/SIGTERM, after
// the iteration in progress); latest.ckpt is swapped to it.
bool checkpoint_due(int iteration, int every, int last_iteration);
// A checkpoint resumed into a run must be that run's: written with the run's config (only the
// iteration and thread counts may change between sittings), at an iteration a run can reach.
void check_checkpoint_belongs(const std::filesystem::path& checkpoint, const Config& run_config,
                              const std::filesystem::path& run_dir);

class Trainer {
 public:
  // Validates every setting, limits the worker threads (train.threads, 0 = all cores) for the
  // trainer's lifetime, builds envs and learner and, for kResume / kInitFrom, loads the latest
  // checkpoint (of the run, or of the source run, which must be below train.iterations). A
  // resumed run is locked; one killed before its first checkpoint starts again (restarted()).
  // Writes nothing.
  //
  // Data-parallel runs (`comm`, common/communicator.hpp; nullptr: this process alone): every
  // rank builds its share of env.num_envs (rl/env_blocks.hpp) and trains the one policy; rank 0
  // alone decides the run directory, locks and writes it (metrics, checkpoints).
  explicit Trainer(RunSetup setup, Communicator* comm = nullptr);

  // Creates and locks a new run's directory (create_run_directory), opens metrics.csv (a
  // resumed run's rows past its checkpoint are dropped; returns how many) and installs the
  // SIGINT/SIGTERM handlers that make train() stop after the iteration in progress.
  int open_run_directory();

  struct Progress {
    const rl::IterationLog& log;
    int first_iteration;  // the iteration this call of train() started from
    int iterations;       // train.iterations
    double elapsed_s;     // since train() started
  };
  struct Summary {
    int iterations_trained = 0;
    long long env_steps = 0;  // in total, from the run's start
    double seconds = 0;
    std::vector<long long> rank_bytes_sent;  // data-parallel runs: each rank's, this sitting
  };
  // Iterates up to train.iterations; open_run_directory() first.
  Summary train(const std::function<void(const Progress&)>& on_iteration);

  const RunSetup& setup() const { return setup_; }
  const Config& config() const { return setup_.config; }
  const TrainSettings& settings() const { return settings_; }
  const rl::RunnerConfig& runner_config() const { return runner_config_; }
  const EvalRequest& eval_request() const { return eval_; }
  const rl::EnvSpec& spec() const { return env_->spec(); }
  int threads() const { return threads_; }
  // A resumed run without an intact checkpoint, trained again from iteration 0.
  bool restarted() const { return restarted_; }
  // Why the checkpoint's episodes could not be continued exactly ("" when they were): e.g. a
  // checkpoint of an older build without the worlds' state (rl::Runner::load).
  const std::string& resume_warning() const { return resume_warning_; }
  int iteration() const { return runner_->iteration(); }
  long long env_steps() const { return runner_->env_steps(); }

  bool writes() const { return comm_->is_root(); }  // this rank writes the run directory
  Communicator& comm() { return *comm_; }

 private:
  int stop_signal();

  SingleProcess single_;
  Communicator* comm_;
  RunSetup setup_;
  TrainSettings settings_;
  rl::PpoConfig ppo_;
  rl::RunnerConfig runner_config_;
  EvalRequest eval_;
  int threads_ = 0;
  bool restarted_ = false;
  bool opened_ = false;
  std::string resume_warning_;
  std::unique_ptr<DirLock> lock_;
  std::unique_ptr<tbb::global_control> parallelism_;
  std::unique_ptr<rl::VecEnv> env_;
  std::unique_ptr<rl::Runner> runner_;
  std::unique_ptr<MetricsLog> metrics_;
};

}  // namespace ogmp::app
