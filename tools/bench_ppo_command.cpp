// `ogmp bench ppo [--envs N] [--steps T] [--obs O] [--actions A] [--threads K] [--json FILE]
// [--peer]`: the learner's throughput on synthetic data with the paper's network (LSTM-128 + MLP
// [200, 100] ELU, separate actor and critic memories) and the loco-manipulation PPO settings (5
// epochs x 4 minibatches). A synthetic VecEnv (random observations and rewards, episodes ending
// with probability 1 / --episode-steps) drives the real Runner, so the timed code is exactly what
// `ogmp train` runs: rollout inference (actor + critic memories, sampling, state storage) and
// the update (GAE + the PPO epochs).
//
// Reported, all measured in this run: update samples/s, achieved GFLOP/s of the update against
// an Eigen sgemm peak (200x128 * 128x4096 on every thread at once), and rollout-inference
// samples/s. --peer runs bench/peers/ppo_torch.py (the same network and update in PyTorch) on
// the same sizes and thread count and prints ours over theirs.
#include <cstdio>
#include <memory>
#include <string>

#include "bench/runs/ppo_bench.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

using bench::PpoBenchOptions;

struct BenchPpoFlags {
  PpoBenchOptions options;
  std::string json;
};

void bench_ppo(const BenchPpoFlags& flags) {
  const nlohmann::json j = bench::run_ppo_bench(flags.options);
  bench::print_ppo_bench(j);
  if (!flags.json.empty()) {
    write_file_atomic(flags.json, j.dump(2) + "\n");
    std::printf("Wrote %s\n", flags.json.c_str());
  }
}

}  // namespace

void add_bench_ppo_command(CLI::App& bench_app) {
  auto flags = std::make_shared<BenchPpoFlags>();
  CLI::App* cmd = bench_app.add_subcommand(
      "ppo", "Recurrent PPO learner throughput (update, inference) vs GEMM peak and PyTorch");
  cmd->add_option("--envs", flags->options.envs, "Envs per rollout")->capture_default_str();
  cmd->add_option("--steps", flags->options.steps, "Steps per env per rollout (BPTT length)")
      ->capture_default_str();
  cmd->add_option("--obs", flags->options.obs, "Observation size")->capture_default_str();
  cmd->add_option("--actions", flags->options.actions, "Action size")->capture_default_str();
  cmd->add_option("--threads", flags->options.threads, "Worker threads, 0 = all cores")
      ->check(thread_count())
      ->capture_default_str();
  // Unset: the loco-manipulation tasks' values (assets/tasks/loco_manipulation.toml).
  cmd->add_option("--memory", flags->options.memory,
                  "Recurrent layer: lstm or gru (default: the task's policy.memory)");
  cmd->add_option("--hidden", flags->options.hidden,
                  "Recurrent units (default: the task's policy.memory_hidden)");
  cmd->add_option("--epochs", flags->options.epochs,
                  "PPO epochs per update (default: the task's ppo.num_learning_epochs)");
  cmd->add_option(
      "--minibatches", flags->options.minibatches,
      "Minibatches per epoch, whole envs each (default: the task's ppo.num_mini_batches)");
  cmd->add_option("--chunk-envs", flags->options.chunk_envs, "Envs per thread task in the update")
      ->capture_default_str();
  cmd->add_option("--episode-steps", flags->options.episode_steps,
                  "Mean synthetic episode length (dones with p = 1/this)")
      ->capture_default_str();
  cmd->add_option("--rounds", flags->options.rounds,
                  "Timed iterations after one warm-up; medians are reported")
      ->capture_default_str();
  cmd->add_option("--products", flags->options.products,
                  "Learner products to time in the same rounds: eigen, onednn-fp32, onednn-bf16 "
                  "(comma-separated; default every one this build and CPU runs)");
  cmd->add_option("--json", flags->json, "Write the results as JSON to this file");
  cmd->add_flag("--peer", flags->options.peer,
                "Also run the PyTorch peer (bench/peers/ppo_torch.py) and print ours over theirs");
  cmd->add_option("--peer-script", flags->options.peer_script,
                  "Peer script (default: bench/peers/ppo_torch.py of this checkout)");
  cmd->add_option("--peer-python", flags->options.peer_python, "Python with Debian's python3-torch")
      ->capture_default_str();
  cmd->callback([flags] { bench_ppo(*flags); });
}

}  // namespace ogmp::tools
