// `ogmp train`: train a policy on a task, checkpoint it, then evaluate it.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/eval_report.hpp"
#include "app/physics_choice.hpp"
#include "app/run_directory.hpp"
#include "app/trainer.hpp"
#include "app/training_progress.hpp"
#include "common/communicator.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "report/learning_curves.hpp"
#include "rl/policy.hpp"
#include "tools/commands.hpp"

namespace fs = std::filesystem;

namespace ogmp::tools {
namespace {

struct TrainFlags {
  app::RunRequest request;
  bool no_eval = false;
  std::string physics = app::kDefaultPhysics;
};

// Training steps Bullet worlds only: its checkpoints hold them (exact resume), which no other
// engine's pool can (engine_mujoco/mujoco_pool.hpp). Another engine evaluates a trained run.
void check_train_physics(const std::string& physics) {
  if (physics == app::kDefaultPhysics) return;
  if (physics == "mujoco") {
    throw Error(
        "--physics mujoco is for evaluation only: training checkpoints its Bullet worlds for "
        "exact resume, which the MuJoCo pool cannot; train on bullet, then run `ogmp eval --run "
        "DIR --physics mujoco`");
  }
  app::check_physics(physics);  // names the known engines
}

void train(app::RunSetup plan, const TrainFlags& f, Communicator& comm) {
  app::Trainer trainer(std::move(plan), &comm);
  if (!trainer.writes()) {  // another rank of a data-parallel run: it trains and prints nothing
    (void)trainer.open_run_directory();
    (void)trainer.train(nullptr);
    return;
  }
  const app::RunSetup& run = trainer.setup();
  const Config& config = trainer.config();
  if (run.start == app::RunStart::kResume && trainer.restarted()) {
    std::printf(
        "%s has no checkpoint yet: starting it again from iteration 0 with its config.toml\n",
        run.dir.string().c_str());
  } else if (run.start == app::RunStart::kResume) {
    std::printf("Resuming %s at iteration %d\n", run.dir.string().c_str(), trainer.iteration());
  } else if (run.start == app::RunStart::kInitFrom) {
    std::printf("Starting from %s at iteration %d (%lld env steps)\n", run.source.string().c_str(),
                trainer.iteration(), trainer.env_steps());
  }
  if (!trainer.resume_warning().empty())
    std::fprintf(stderr, "warning: %s\n", trainer.resume_warning().c_str());
  const int dropped = trainer.open_run_directory();
  if (dropped > 0) {
    std::printf(
        "metrics.csv: dropped %d rows past the checkpoint's iteration %d (they are trained "
        "again)\n",
        dropped, trainer.iteration());
  }
  const std::string task = config.string("task");
  const std::string what = config.has("robot") ? task + " with " + config.string("robot") : task;
  std::printf(
      "Training %s: %d envs x %d steps per iteration, %d iterations, %d threads, seed %llu -> %s\n",
      what.c_str(), static_cast<int>(config.integer("env.num_envs")),
      trainer.runner_config().steps_per_env, trainer.settings().iterations, trainer.threads(),
      static_cast<unsigned long long>(trainer.runner_config().seed), run.dir.string().c_str());
  if (comm.size() > 1) {
    std::printf("Data-parallel over %d MPI ranks: %d envs and %d threads on each\n", comm.size(),
                trainer.spec().num_envs, trainer.threads());
  }
  std::fflush(stdout);

  const app::Trainer::Summary done = trainer.train([&](const app::Trainer::Progress& p) {
    std::printf("%s\n", app::progress_line(trainer.spec(), p).c_str());
    std::fflush(stdout);
  });
  std::printf("Trained %d iterations (%lld env steps) in %s\n", done.iterations_trained,
              done.env_steps, app::format_duration(done.seconds).c_str());
  if (!done.rank_bytes_sent.empty() && done.iterations_trained > 0) {
    // What the ranks exchanged (MPI payload, the broadcast and checkpoints included).
    std::printf("MPI traffic: bytes sent per iteration by rank");
    for (size_t r = 0; r < done.rank_bytes_sent.size(); ++r) {
      std::printf(" %zu: %lld", r, done.rank_bytes_sent[r] / done.iterations_trained);
    }
    std::printf("\n");
  }

  report::write_learning_curves(run.dir);
  if (f.no_eval) return;
  rl::Policy policy(rl::latest_checkpoint(run.dir));
  const app::EvalRequest& eval = trainer.eval_request();
  const rl::EvalResult r = app::run_evaluation(config, policy, eval, run.dir / "plots");
  app::print_eval_table(r, task, eval.seed);
  const nlohmann::json j = app::eval_json(r, task, eval.seed);
  write_file_atomic(run.dir / "eval.json", j.dump(2) + "\n");
  std::printf("\nWrote %s, learning_curves.svg and plots/\n",
              (run.dir / "eval.json").string().c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto flags = std::make_shared<TrainFlags>();
  flags->request.task = "reach-avoid";
  CLI::App* cmd = app.add_subcommand("train", "Train a policy on a task, then evaluate it");
  CLI::Option* task = cmd->add_option("--task", flags->request.task,
                                      "Task to train (its defaults: assets/tasks/<task>.toml)")
                          ->capture_default_str();
  cmd->add_option("--robot", flags->request.robot,
                  "Robot for a loco-manipulation task (robot): hector_v1, berkeley_humanoid, "
                  "unitree_g1, unitree_h1");
  cmd->add_option("--envs", flags->request.envs, "Parallel environments (env.num_envs)");
  cmd->add_option("--threads", flags->request.threads,
                  "Worker threads, 0 = all cores (train.threads)");
  cmd->add_option("--iterations", flags->request.iterations, "PPO iterations (train.iterations)");
  cmd->add_option("--seed", flags->request.seed, "Random seed (train.seed)");
  cmd->add_option("--out", flags->request.out, "Run directory (default runs/<task>/<UTC time>)");
  cmd->add_option("--config", flags->request.config_file, "TOML file overriding the task defaults");
  cmd->add_option("--set", flags->request.sets,
                  "Override one key, e.g. --set ppo.learning_rate=3e-4 (repeatable)");
  cmd->add_option("--resume", flags->request.resume,
                  "Continue the run in this directory from its latest checkpoint");
  cmd->add_option("--init-from", flags->request.init_from,
                  "Start a new run (--out) from this run's latest checkpoint, with its config and "
                  "your --set changes");
  cmd->add_flag("--no-eval", flags->no_eval, "Skip the evaluation after training");
  cmd->add_option("--physics", flags->physics,
                  "What steps the worlds: bullet only (mujoco is for `ogmp eval`)")
      ->capture_default_str();
  cmd->callback([flags, task] {
    check_train_physics(flags->physics);
    flags->request.task_given = task->count() > 0;
    // The ranks of `mpirun -np R ogmp train` (one process otherwise); MPI starts here, with the
    // run's timeout for silent ranks.
    const app::RunSetup plan = app::plan_run(flags->request);
    std::unique_ptr<Communicator> comm =
        make_world_communicator(app::train_settings_from(plan.config).rank_timeout_s);
    if (comm->size() == 1) return train(plan, *flags, *comm);
    try {
      train(plan, *flags, *comm);
    } catch (const std::exception& e) {
      comm->abort(e.what());  // a rank that cannot go on ends the job, naming itself
    }
  });
}

}  // namespace ogmp::tools
