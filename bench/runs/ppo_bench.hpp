#pragma once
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
// samples/s; with oneDNN in the build, the same learner on oneDNN's products (f32, and bf16 where
// the CPU has bf16 dot products) timed in the same rounds, as speed-ups over Eigen, with the
// instruction set and implementation oneDNN picked. --peer runs bench/peers/ppo_torch.py (the same
// network and update in PyTorch) on the same sizes and thread count and prints ours over theirs.
#include <nlohmann/json.hpp>
#include <string>

namespace ogmp::bench {

// `ogmp bench ppo`: the learner (rollout inference + PPO update) on synthetic data against an
// Eigen sgemm peak measured in the same run; with `peer`, the PyTorch peer on the same sizes.
struct PpoBenchOptions {
  int envs = 4096, steps = 32, obs = 41, actions = 12, threads = 0;  // threads 0 = all cores
  // "" / 0: the loco-manipulation tasks' value ([policy] memory, memory_hidden, [ppo]
  // num_learning_epochs, num_mini_batches in assets/tasks/loco_manipulation.toml).
  std::string memory;
  int hidden = 0;
  int epochs = 0, minibatches = 0;
  int chunk_envs = 64, rounds = 3;
  int episode_steps = 450;  // BH soccer: 15 s at 30 Hz
  // The learner's products to time, interleaved round by round: "eigen", "onednn-fp32",
  // "onednn-bf16" (comma-separated); "" = every one this build and CPU can run. The first is
  // the one the top-level figures describe.
  std::string products;
  bool peer = false;
  std::string peer_script,
      peer_python = "/usr/bin/python3";  // script "" = bench/peers/ppo_torch.py
};
nlohmann::json run_ppo_bench(const PpoBenchOptions& o);
void print_ppo_bench(const nlohmann::json& j);

}  // namespace ogmp::bench
