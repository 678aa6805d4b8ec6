#pragma once
// The training loop the learner tests share (training_test.cpp on Eigen's products,
// onednn_training_test.cpp on oneDNN's): a small reach-avoid run trained for a number of
// iterations on a thread count, optionally saved at half time or resumed from a checkpoint, and
// what to compare bit for bit: the logged figures and the final parameters.
#include <tbb/global_control.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "rl/runner.hpp"
#include "tasks/reach_avoid/reach_avoid_env.hpp"
#include "tests/support/learner_settings.hpp"

namespace ogmp::test {

struct TrainingSetup {
  tasks::ReachAvoidSettings env;
  rl::ActorCriticSpec model;
  rl::PpoConfig ppo = test_ppo_config();
  rl::RunnerConfig runner = test_runner_config();
};

// 300 envs (not a multiple of the chunk sizes), MLP [32, 32], 8 steps per env, Eigen.
inline TrainingSetup small_reach_avoid_setup() {
  const Config c =
      Config::from_file(std::string(OGMP_SOURCE_DIR) + "/assets/tasks/reach-avoid.toml");
  TrainingSetup s;
  s.env = tasks::ReachAvoidSettings::from_config(c);
  s.env.num_envs = 300;
  s.model.obs_dim = tasks::ReachAvoidEnv::kObsDim;
  s.model.action_dim = tasks::ReachAvoidEnv::kActionDim;
  s.model.actor_hidden = {32, 32};
  s.model.critic_hidden = {32, 32};
  s.model.init_noise_std = 1.0f;
  s.ppo.chunk_size = 256;
  s.runner.steps_per_env = 8;
  s.runner.seed = 9;
  return s;
}

// The same with a recurrent memory of 16 units.
inline TrainingSetup with_memory(TrainingSetup s, rl::MemoryKind kind) {
  s.model.memory = kind;
  s.model.memory_hidden = 16;
  s.ppo.chunk_size = 8 * 24;  // 24 whole envs per chunk: 75 envs per minibatch span 4 chunks
  return s;
}

struct TrainingTrace {
  std::vector<double> numbers;  // per iteration: return, length, loss, KL, rate, reward terms
  Eigen::VectorXf params;
};

inline TrainingTrace train(const TrainingSetup& s, int iterations, int threads,
                           const std::filesystem::path* save_at_half = nullptr,
                           const std::filesystem::path* resume_from = nullptr) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                         static_cast<size_t>(threads));
  tasks::ReachAvoidEnv env(s.env);
  rl::Runner runner(env, s.model, s.ppo, s.runner);
  if (resume_from != nullptr) runner.load(*resume_from);
  TrainingTrace t;
  while (runner.iteration() < iterations) {
    const rl::IterationLog log = runner.iterate();
    t.numbers.insert(t.numbers.end(),
                     {log.mean_return, log.mean_length, log.update.mean.total, log.update.mean.kl,
                      static_cast<double>(log.update.learning_rate)});
    for (double v : log.reward_terms) t.numbers.push_back(v);
    if (save_at_half != nullptr && runner.iteration() == iterations / 2)
      runner.save(*save_at_half, "");
  }
  t.params = runner.model().params().values();
  return t;
}

inline bool same_bits(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<size_t>(a.size())) == 0;
}

// Two runs of the same setup logged the same figures and ended on the same parameters.
inline void check_same_run(const TrainingTrace& a, const TrainingTrace& b) {
  REQUIRE(a.numbers.size() == b.numbers.size());
  for (size_t i = 0; i < a.numbers.size(); ++i) CHECK(a.numbers[i] == b.numbers[i]);
  CHECK(same_bits(a.params, b.params));
}

// A run resumed from the straight run's half-time checkpoint logged the second half of the
// straight run's figures and ended on its parameters.
inline void check_resumed_continues(const TrainingTrace& straight, const TrainingTrace& resumed) {
  REQUIRE(resumed.numbers.size() * 2 == straight.numbers.size());
  const size_t half = straight.numbers.size() / 2;
  for (size_t i = 0; i < resumed.numbers.size(); ++i)
    CHECK(resumed.numbers[i] == straight.numbers[half + i]);
  CHECK(same_bits(straight.params, resumed.params));
}

}  // namespace ogmp::test
