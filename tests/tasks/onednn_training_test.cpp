// The learner on the oneDNN path (learner.gemm = "onednn", fp32 and bf16) on a real task:
// bitwise the same on 1 and 2 threads, an exact resume, and the update's first forward pass
// reproducing the rollout's action means and values bit for bit (so the first minibatch starts
// from the policy that acted). Skipped in a build without oneDNN.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>

#include "rl/onednn_gemm.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tasks/reach_avoid_training.hpp"

using namespace ogmp;
using test::check_resumed_continues;
using test::check_same_run;
using test::train;

namespace {

// training_test.cpp's setups on oneDNN's products.
test::TrainingSetup onednn_setup(rl::Precision precision, rl::MemoryKind memory) {
  test::TrainingSetup s = test::small_reach_avoid_setup();
  if (memory != rl::MemoryKind::kNone) s = test::with_memory(s, memory);
  s.model.products = {rl::GemmBackend::kOnednn, precision};
  return s;
}

const rl::Precision kPrecisions[] = {rl::Precision::kFp32, rl::Precision::kBf16};

}  // namespace

TEST_CASE("oneDNN training is bitwise identical on 1 and 2 threads",
          "[integration][determinism][onednn]") {
  if (!rl::onednn_built()) return;
  for (rl::Precision p : kPrecisions) {
    for (rl::MemoryKind memory : {rl::MemoryKind::kNone, rl::MemoryKind::kLstm}) {
      INFO(rl::precision_name(p) << ", memory " << rl::memory_kind_name(memory));
      const test::TrainingSetup s = onednn_setup(p, memory);
      check_same_run(train(s, 3, 1), train(s, 3, 2));
    }
  }
}

TEST_CASE("a oneDNN run stopped and resumed continues bit-exactly",
          "[integration][checkpoint][onednn]") {
  if (!rl::onednn_built()) return;
  const test::TempDir dir("onednn_resume");
  for (rl::Precision p : kPrecisions) {
    INFO(rl::precision_name(p));
    const test::TrainingSetup s = onednn_setup(p, rl::MemoryKind::kNone);
    const auto file = dir.path() / ("resume_" + rl::precision_name(p) + ".ckpt");
    const test::TrainingTrace straight = train(s, 4, 2, &file);
    check_resumed_continues(straight, train(s, 4, 1, nullptr, &file));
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
      const test::TrainingSetup s = onednn_setup(p, memory);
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
