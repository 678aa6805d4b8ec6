// The learner on a real task: determinism across thread counts, exact resume, and the
// rollout's time-out bootstrapping.
#include <catch2/catch.hpp>
#include <filesystem>

#include "tests/support/scripted_env.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/tasks/reach_avoid_training.hpp"

using namespace ogmp;
using test::check_resumed_continues;
using test::check_same_run;
using test::train;

TEST_CASE("training is bitwise identical on 1 and 2 threads", "[integration][determinism]") {
  const test::TrainingSetup s = test::small_reach_avoid_setup();
  check_same_run(train(s, 3, 1), train(s, 3, 2));
}

TEST_CASE("a run stopped and resumed continues bit-exactly", "[integration][checkpoint]") {
  const test::TrainingSetup s = test::small_reach_avoid_setup();
  const auto file = test::scratch("resume_test.ckpt");
  // The resumed run logs iterations 3 and 4: the second half of the straight run.
  const test::TrainingTrace straight = train(s, 4, 2, &file);
  check_resumed_continues(straight, train(s, 4, 2, nullptr, &file));
  std::filesystem::remove(file);
}

TEST_CASE("recurrent training is bitwise identical on 1 and 2 threads",
          "[integration][determinism][recurrent]") {
  for (rl::MemoryKind kind : {rl::MemoryKind::kLstm, rl::MemoryKind::kGru}) {
    const test::TrainingSetup s = test::with_memory(test::small_reach_avoid_setup(), kind);
    check_same_run(train(s, 3, 1), train(s, 3, 2));
  }
}

TEST_CASE("a recurrent run stopped and resumed continues bit-exactly",
          "[integration][checkpoint][recurrent]") {
  // The memory states carried across the checkpoint are part of what is saved.
  const test::TrainingSetup s =
      test::with_memory(test::small_reach_avoid_setup(), rl::MemoryKind::kLstm);
  const auto file = test::scratch("resume_recurrent_test.ckpt");
  const test::TrainingTrace straight = train(s, 4, 2, &file);
  check_resumed_continues(straight, train(s, 4, 1, nullptr, &file));
  std::filesystem::remove(file);
}

namespace {

// One env, constant reward 1, truncated every second step: checks the time-out bootstrap.
class TwoStepEnv final : public ogmp::test::ScriptedEnv {
 public:
  TwoStepEnv() : ScriptedEnv(1, 2) {}
  void step(const Eigen::MatrixXf&) override {
    ++t_;
    batch_.truncated[0] = t_ % 2 == 0;
  }
};

}  // namespace

TEST_CASE("time-outs are bootstrapped with gamma * V(s_t)", "[rl][gae]") {
  TwoStepEnv env;
  rl::ActorCriticSpec m;
  m.obs_dim = 1;
  m.action_dim = 1;
  m.actor_hidden = {4};
  m.critic_hidden = {4};
  m.init_noise_std = 1.0f;
  rl::PpoConfig ppo = test::test_ppo_config();
  ppo.num_mini_batches = 1;
  rl::RunnerConfig rc = test::test_runner_config();
  rc.steps_per_env = 4;
  rl::Runner runner(env, m, ppo, rc);
  runner.iterate();
  const rl::RolloutBuffer& b = runner.buffer();
  // The buffer holds the rollout as collected; the update changed only the network.
  for (int t = 0; t < 4; ++t) {
    const bool truncated = (t + 1) % 2 == 0;
    CHECK(b.dones[t] == (truncated ? 1 : 0));
    CHECK(b.rewards[t] == Approx(1.0f + (truncated ? ppo.gamma * b.values[t] : 0.0f)));
  }
}
