// The learner on the oneDNN path (learner.gemm = "onednn", fp32 and bf16) on a real task:
// bitwise the same on 1 and 2 threads, an exact resume, and the update's first forward pass
// reproducing the rollout's action means and values bit for bit (so the first minibatch starts
// from the policy that acted). Skipped in a build without oneDNN.
#include <tbb/global_control.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>

#include "common/config.hpp"
#include "rl/onednn_gemm.hpp"
#include "rl/runner.hpp"
#include "tasks/reach_avoid/reach_avoid_env.hpp"
#include "tests/support/learner_settings.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;

namespace {

struct Setup {
  tasks::ReachAvoidSettings env;
  rl::ActorCriticSpec model;
  rl::PpoConfig ppo = test::test_ppo_config();
  rl::RunnerConfig runner = test::test_runner_config();
};

Setup onednn_setup(rl::Precision precision, rl::MemoryKind memory) {
  const Config c =
      Config::from_file(std::string(OGMP_SOURCE_DIR) + "/assets/tasks/reach-avoid.toml");
  Setup s;
  s.env = tasks::ReachAvoidSettings::from_config(c);
  s.env.num_envs = 300;  // not a multiple of the chunk sizes
  s.model.obs_dim = tasks::ReachAvoidEnv::kObsDim;
  s.model.action_dim = tasks::ReachAvoidEnv::kActionDim;
  s.model.actor_hidden = {32, 32};
  s.model.critic_hidden = {32, 32};
  s.model.init_noise_std = 1.0f;
  s.model.memory = memory;
  s.model.memory_hidden = 16;
  s.model.products = {rl::GemmBackend::kOnednn, precision};
  s.ppo.chunk_size = memory == rl::MemoryKind::kNone ? 256 : 8 * 24;
  s.runner.steps_per_env = 8;
  s.runner.seed = 9;
  return s;
}

bool same_bits(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<size_t>(a.size())) == 0;
}

struct Trace {
  std::vector<double> numbers;
  Eigen::VectorXf params;
};

Trace train(const Setup& s, int iterations, int threads,
            const std::filesystem::path* save_at_half = nullptr,
            const std::filesystem::path* resume_from = nullptr) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism,
                         static_cast<size_t>(threads));
  tasks::ReachAvoidEnv env(s.env);
  rl::Runner runner(env, s.model, s.ppo, s.runner);
  if (resume_from != nullptr) runner.load(*resume_from);
  Trace t;
  while (runner.iteration() < iterations) {
    const rl::IterationLog log = runner.iterate();
    t.numbers.insert(t.numbers.end(), {log.mean_return, log.update.mean.total, log.update.mean.kl,
                                       static_cast<double>(log.update.learning_rate)});
    if (save_at_half != nullptr && runner.iteration() == iterations / 2)
      runner.save(*save_at_half, "");
  }
  t.params = runner.model().params().values();
  return t;
}

const rl::Precision kPrecisions[] = {rl::Precision::kFp32, rl::Precision::kBf16};

}  // namespace

TEST_CASE("oneDNN training is bitwise identical on 1 and 2 threads",
          "[integration][determinism][onednn]") {
  if (!rl::onednn_built()) return;
  for (rl::Precision p : kPrecisions) {
    for (rl::MemoryKind memory : {rl::MemoryKind::kNone, rl::MemoryKind::kLstm}) {
      INFO(rl::precision_name(p) << ", memory " << rl::memory_kind_name(memory));
      const Setup s = onednn_setup(p, memory);
      const Trace one = train(s, 3, 1);
      const Trace two = train(s, 3, 2);
      CHECK(one.numbers == two.numbers);
      CHECK(same_bits(one.params, two.params));
    }
  }
}

TEST_CASE("a oneDNN run stopped and resumed continues bit-exactly",
          "[integration][checkpoint][onednn]") {
  if (!rl::onednn_built()) return;
  const test::TempDir dir("onednn_resume");
  for (rl::Precision p : kPrecisions) {
    INFO(rl::precision_name(p));
    const Setup s = onednn_setup(p, rl::MemoryKind::kNone);
    const auto file = dir.path() / ("resume_" + rl::precision_name(p) + ".ckpt");
    const Trace straight = train(s, 4, 2, &file);
    const Trace resumed = train(s, 4, 1, nullptr, &file);
    REQUIRE(resumed.numbers.size() * 2 == straight.numbers.size());
    const std::vector<double> second_half(
        straight.numbers.begin() + static_cast<std::ptrdiff_t>(resumed.numbers.size()),
        straight.numbers.end());
    CHECK(resumed.numbers == second_half);
    CHECK(same_bits(straight.params, resumed.params));
  }
}

TEST_CASE("the update's first forward pass reproduces the rollout's policy bit for bit",
          "[integration][onednn]") {
  // Rollout inference runs 256-env chunks one step at a time; the update runs other column
  // counts (chunks of permuted samples, or whole envs over all steps). With both on the same
  // products the action means and values must agree exactly: the first minibatch's
  // probability ratios are then those of the policy that acted.
  if (!rl::onednn_built()) return;
  for (rl::Precision p : kPrecisions) {
    for (rl::MemoryKind memory : {rl::MemoryKind::kNone, rl::MemoryKind::kLstm}) {
      INFO(rl::precision_name(p) << ", memory " << rl::memory_kind_name(memory));
      const Setup s = onednn_setup(p, memory);
      tasks::ReachAvoidEnv env(s.env);
      rl::Runner runner(env, s.model, s.ppo, s.runner);
      const Eigen::VectorXf acted = runner.model().params().values();
      runner.iterate();
      const rl::RolloutBuffer& b = runner.buffer();
      const rl::ActorCritic& model = runner.model();
      rl::ActorCritic::Workspace ws;
      // The update's first chunk shape: chunk_size samples, or chunk_size / T whole envs.
      const int envs = memory == rl::MemoryKind::kNone ? 0 : s.ppo.chunk_size / b.steps;
      const Eigen::Index m =
          memory == rl::MemoryKind::kNone ? s.ppo.chunk_size : Eigen::Index{envs} * b.steps;
      Eigen::MatrixXf obs(b.obs.rows(), m), mu_rollout(b.mu.rows(), m);
      Eigen::VectorXf v_rollout(m);
      std::vector<uint8_t> reset(static_cast<size_t>(m), 0);
      for (Eigen::Index j = 0; j < m; ++j) {
        // Feedforward: samples 7, 14, ... (any order); recurrent: step t of env e at t*envs + e.
        const Eigen::Index t = memory == rl::MemoryKind::kNone ? 0 : j / envs;
        const Eigen::Index i = memory == rl::MemoryKind::kNone
                                   ? (7 * j) % b.size()
                                   : b.index(static_cast<int>(t), static_cast<int>(j % envs));
        obs.col(j) = b.obs.col(i);
        mu_rollout.col(j) = b.mu.col(i);
        v_rollout[j] = b.values[i];
        if (t > 0 && b.dones[b.index(static_cast<int>(t - 1), static_cast<int>(j % envs))])
          reset[static_cast<size_t>(j)] = 1;
      }
      rl::Recurrence actor_rec, critic_rec;
      Eigen::MatrixXf actor_state, critic_state;
      if (memory != rl::MemoryKind::kNone) {
        actor_state = b.actor_state.leftCols(envs);
        critic_state = b.critic_state.leftCols(envs);
        actor_rec = {envs, actor_state.data(), reset.data()};
        critic_rec = {envs, critic_state.data(), reset.data()};
      }
      const Eigen::MatrixXf mu = model.actor_forward(acted.data(), obs, ws, actor_rec);
      const Eigen::MatrixXf v = model.critic_forward(acted.data(), obs, ws, critic_rec);
      CHECK(std::memcmp(mu.data(), mu_rollout.data(), sizeof(float) * mu.size()) == 0);
      CHECK(std::memcmp(v.data(), v_rollout.data(), sizeof(float) * v.size()) == 0);
    }
  }
}
