// The learner on a real task: determinism across thread counts, exact resume, and the
// rollout's time-out bootstrapping.
#include <tbb/global_control.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "common/config.hpp"
#include "rl/runner.hpp"
#include "tasks/reach_avoid/reach_avoid_env.hpp"
#include "tests/support/learner_settings.hpp"
#include "tests/support/scripted_env.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;

namespace {

struct Setup {
  tasks::ReachAvoidSettings env;
  rl::ActorCriticSpec model;
  rl::PpoConfig ppo = test::test_ppo_config();
  rl::RunnerConfig runner = test::test_runner_config();
};

Setup small_setup() {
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
  s.ppo.chunk_size = 256;
  s.runner.steps_per_env = 8;
  s.runner.seed = 9;
  return s;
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

}  // namespace

TEST_CASE("training is bitwise identical on 1 and 2 threads", "[integration][determinism]") {
  const Setup s = small_setup();
  const Trace one = train(s, 3, 1);
  const Trace two = train(s, 3, 2);
  REQUIRE(one.numbers.size() == two.numbers.size());
  for (size_t i = 0; i < one.numbers.size(); ++i) CHECK(one.numbers[i] == two.numbers[i]);
  CHECK(std::memcmp(one.params.data(), two.params.data(),
                    sizeof(float) * static_cast<size_t>(one.params.size())) == 0);
}

TEST_CASE("a run stopped and resumed continues bit-exactly", "[integration][checkpoint]") {
  const Setup s = small_setup();
  const auto file = test::scratch("resume_test.ckpt");
  const Trace straight = train(s, 4, 2, &file);
  const Trace resumed = train(s, 4, 2, nullptr, &file);
  // The resumed run logs iterations 3 and 4: compare them with the second half of the straight run.
  REQUIRE(resumed.numbers.size() * 2 == straight.numbers.size());
  const size_t half = straight.numbers.size() / 2;
  for (size_t i = 0; i < resumed.numbers.size(); ++i)
    CHECK(resumed.numbers[i] == straight.numbers[half + i]);
  CHECK(std::memcmp(straight.params.data(), resumed.params.data(),
                    sizeof(float) * static_cast<size_t>(straight.params.size())) == 0);
  std::filesystem::remove(file);
}

namespace {

Setup recurrent_setup(rl::MemoryKind kind) {
  Setup s = small_setup();
  s.model.memory = kind;
  s.model.memory_hidden = 16;
  s.ppo.chunk_size = 8 * 24;  // 24 whole envs per chunk: 75 envs per minibatch span 4 chunks
  return s;
}

}  // namespace

TEST_CASE("recurrent training is bitwise identical on 1 and 2 threads",
          "[integration][determinism][recurrent]") {
  for (rl::MemoryKind kind : {rl::MemoryKind::kLstm, rl::MemoryKind::kGru}) {
    const Setup s = recurrent_setup(kind);
    const Trace one = train(s, 3, 1);
    const Trace two = train(s, 3, 2);
    REQUIRE(one.numbers.size() == two.numbers.size());
    for (size_t i = 0; i < one.numbers.size(); ++i) CHECK(one.numbers[i] == two.numbers[i]);
    CHECK(std::memcmp(one.params.data(), two.params.data(),
                      sizeof(float) * static_cast<size_t>(one.params.size())) == 0);
  }
}

TEST_CASE("a recurrent run stopped and resumed continues bit-exactly",
          "[integration][checkpoint][recurrent]") {
  // The memory states carried across the checkpoint are part of what is saved.
  const Setup s = recurrent_setup(rl::MemoryKind::kLstm);
  const auto file = test::scratch("resume_recurrent_test.ckpt");
  const Trace straight = train(s, 4, 2, &file);
  const Trace resumed = train(s, 4, 1, nullptr, &file);
  REQUIRE(resumed.numbers.size() * 2 == straight.numbers.size());
  const size_t half = straight.numbers.size() / 2;
  for (size_t i = 0; i < resumed.numbers.size(); ++i)
    CHECK(resumed.numbers[i] == straight.numbers[half + i]);
  CHECK(std::memcmp(straight.params.data(), resumed.params.data(),
                    sizeof(float) * static_cast<size_t>(straight.params.size())) == 0);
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
