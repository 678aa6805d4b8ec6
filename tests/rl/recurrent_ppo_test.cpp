// The recurrent learner: the PPO loss gradient through the memories (BPTT with resets at dones),
// its thread independence, the rollout's hidden-state bookkeeping and the inference policy.
#include <tbb/global_control.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "rl/gaussian.hpp"
#include "rl/onednn_gemm.hpp"
#include "rl/policy.hpp"
#include "rl/ppo.hpp"
#include "rl/runner.hpp"
#include "tests/rl/gradient_check.hpp"
#include "tests/rl/recurrent_check.hpp"
#include "tests/support/learner_settings.hpp"
#include "tests/support/scripted_env.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using namespace ogmp::rl;

namespace {

constexpr int kT = 4, kN = 5, kObs = 3, kAct = 2;

ActorCriticSpec recurrent_spec(MemoryKind kind) {
  ActorCriticSpec s;
  s.obs_dim = kObs;
  s.action_dim = kAct;
  s.actor_hidden = {6};
  s.critic_hidden = {5};
  s.init_noise_std = 0.7f;
  s.memory = kind;
  s.memory_hidden = 4;
  return s;
}

// A rollout collected by the model itself (so ratios start near 1), with dones inside it and
// non-zero states carried into step 0.
struct Fixture {
  std::unique_ptr<ActorCritic> model;
  std::unique_ptr<RolloutBuffer> buffer;

  explicit Fixture(MemoryKind kind, const LearnerProducts& products = {}) {
    ActorCriticSpec spec = recurrent_spec(kind);
    spec.products = products;
    model = std::make_unique<ActorCritic>(spec, 11);
    buffer = std::make_unique<RolloutBuffer>(kT, kN, kObs, kAct);
    RolloutBuffer& b = *buffer;
    b.allocate_states(model->actor_state_rows(), model->critic_state_rows());
    Rng rng(5, 5);
    b.obs = test::random_matrix(kObs, kT * kN, rng);
    b.dones.setZero();
    b.dones[b.index(1, 0)] = 1;
    b.dones[b.index(0, 3)] = 1;
    b.dones[b.index(2, 3)] = 1;
    b.actor_state.leftCols(kN) = test::random_matrix(model->actor_state_rows(), kN, rng, 0.5f);
    b.critic_state.leftCols(kN) = test::random_matrix(model->critic_state_rows(), kN, rng, 0.5f);
    std::vector<uint8_t> reset(kT * kN, 0);
    for (int t = 1; t < kT; ++t)
      for (int e = 0; e < kN; ++e)
        reset[static_cast<size_t>(b.index(t, e))] = b.dones[b.index(t - 1, e)];
    b.log_std = model->log_std(model->params().data());
    ActorCritic::Workspace ws;
    const float* p = model->params().data();
    const Eigen::MatrixXf mu =
        model->actor_forward(p, b.obs, ws, {kN, b.actor_state.data(), reset.data()});
    const Eigen::MatrixXf v =
        model->critic_forward(p, b.obs, ws, {kN, b.critic_state.data(), reset.data()});
    for (Eigen::Index i = 0; i < b.size(); ++i) {
      for (int a = 0; a < kAct; ++a) b.actions(a, i) = mu(a, i) + 0.7f * rng.normal();
      b.mu.col(i) = mu.col(i);
      b.advantages[i] = rng.normal();
      b.returns[i] = v(0, i) + rng.normal();
      b.values[i] = v(0, i) + (i % 3 == 0 ? 0.8f : 0.05f * rng.normal());
    }
    Eigen::VectorXf lp;
    gaussian_log_prob(b.actions, mu, b.log_std, lp);
    for (Eigen::Index i = 0; i < b.size(); ++i)
      b.log_prob[i] = lp[i] + (i % 4 == 1 ? -1.0f : 0.05f * rng.normal());
  }
};

void check_recurrent_ppo_gradient(const LearnerProducts& products) {
  for (MemoryKind kind : {MemoryKind::kLstm, MemoryKind::kGru}) {
    INFO("memory " << memory_kind_name(kind));
    Fixture f(kind, products);
    PpoConfig cfg = test::test_ppo_config();
    cfg.entropy_coef = 0.01f;
    cfg.chunk_size = kT;  // one env per chunk: several chunks in the minibatch
    Ppo ppo(*f.model, cfg, 1);
    Eigen::VectorXf grad, scratch;
    // Envs 1..4: env 3 has two dones inside the rollout.
    const PpoLosses l = ppo.recurrent_minibatch_gradient(*f.buffer, 1, 4, grad);
    CHECK(l.clip_fraction > 0.0);
    auto loss = [&] { return ppo.recurrent_minibatch_gradient(*f.buffer, 1, 4, scratch).total; };
    test::check_gradient(f.model->params().values(), loss, grad, 1e-2, 2e-2);
  }
}

void check_recurrent_thread_independence(MemoryKind kind, const LearnerProducts& products) {
  PpoConfig cfg = test::test_ppo_config();
  cfg.chunk_size = kT;
  Eigen::VectorXf g1, g2;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    Fixture f(kind, products);
    Ppo ppo(*f.model, cfg, 1);
    ppo.recurrent_minibatch_gradient(*f.buffer, 0, kN, g1);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    Fixture f(kind, products);
    Ppo ppo(*f.model, cfg, 1);
    ppo.recurrent_minibatch_gradient(*f.buffer, 0, kN, g2);
  }
  REQUIRE(g1.size() == g2.size());
  CHECK(std::memcmp(g1.data(), g2.data(), sizeof(float) * static_cast<size_t>(g1.size())) == 0);
}

}  // namespace

TEST_CASE("recurrent PPO loss gradient matches finite differences", "[rl][ppo][recurrent]") {
  check_recurrent_ppo_gradient({});
}

TEST_CASE("recurrent PPO gradients do not depend on the thread count",
          "[rl][ppo][recurrent][determinism]") {
  check_recurrent_thread_independence(MemoryKind::kLstm, {});
}

TEST_CASE(
    "recurrent PPO on the oneDNN path: gradients match finite differences (f32), and no "
    "precision depends on the thread count",
    "[rl][ppo][recurrent][onednn][determinism]") {
  if (!onednn_built()) return;
  check_recurrent_ppo_gradient({GemmBackend::kOnednn, Precision::kFp32});
  for (MemoryKind kind : {MemoryKind::kLstm, MemoryKind::kGru}) {
    check_recurrent_thread_independence(kind, {GemmBackend::kOnednn, Precision::kFp32});
    check_recurrent_thread_independence(kind, {GemmBackend::kOnednn, Precision::kBf16});
  }
}

TEST_CASE("a recurrent update needs at least one env per minibatch",
          "[rl][ppo][recurrent][bad_input]") {
  Fixture f(MemoryKind::kGru);
  PpoConfig cfg = test::test_ppo_config();
  cfg.num_mini_batches = kN + 1;
  Ppo ppo(*f.model, cfg, 1);
  CHECK_THROWS_WITH(ppo.update(*f.buffer),
                    Catch::Contains("num_mini_batches") && Catch::Contains("envs"));
}

namespace {

// Two envs whose observation is the step count; env 0 ends its episode every 3 steps, env 1 never.
class CountingEnv final : public ogmp::test::ScriptedEnv {
 public:
  CountingEnv() : ScriptedEnv(2, 100) {}
  void reset(uint64_t seed) override {
    ScriptedEnv::reset(seed);
    batch_.obs.setConstant(0.1f);
  }
  void step(const Eigen::MatrixXf&) override {
    ++t_;
    batch_.terminated[0] = t_ % 3 == 0;
    batch_.obs.setConstant(0.1f * static_cast<float>(t_ % 5 + 1));
  }
};

}  // namespace

TEST_CASE("rollouts store each step's memory state and zero it after a done",
          "[rl][recurrent][runner]") {
  CountingEnv env;
  ActorCriticSpec m = recurrent_spec(MemoryKind::kLstm);
  m.obs_dim = 1;
  m.action_dim = 1;
  PpoConfig ppo = test::test_ppo_config();
  ppo.num_mini_batches = 1;
  RunnerConfig rc = test::test_runner_config();
  rc.steps_per_env = 7;
  rc.empirical_normalization = false;
  Runner runner(env, m, ppo, rc);
  // Replay the rollout with the parameters it was collected with.
  const Eigen::VectorXf collected_with = runner.model().params().values();
  runner.iterate();
  const RolloutBuffer& b = runner.buffer();
  Eigen::VectorXf after_update = runner.model().params().values();
  runner.model().params().values() = collected_with;
  const float* p = runner.model().params().data();
  Normalizer identity(1);
  for (int t = 0; t < rc.steps_per_env; ++t) {
    for (int e = 0; e < 2; ++e) {
      const Eigen::VectorXf stored = b.actor_state.col(b.index(t, e));
      const bool after_done = t > 0 && b.dones[b.index(t - 1, e)];
      if (t == 0 || after_done) {
        CHECK(stored.cwiseAbs().maxCoeff() == 0.0f);  // first rollout: all zero; then reset
        continue;
      }
      // Otherwise it is the state one step of the actor memory made from the previous one.
      ActorCritic::Workspace ws;
      const Eigen::VectorXf prev = b.actor_state.col(b.index(t - 1, e));
      runner.model().actor_forward(p, b.obs.col(b.index(t - 1, e)), ws, {1, prev.data(), nullptr});
      Eigen::MatrixXf next(prev.size(), 1);
      runner.model().actor_final_state(ws, next);
      CHECK((next.col(0) - stored).cwiseAbs().maxCoeff() == 0.0f);
    }
  }
  CHECK(b.dones[b.index(2, 0)] == 1);
  CHECK(b.dones[b.index(2, 1)] == 0);
  // The state carried into the next rollout is the one after the last step (nonzero for env 1).
  CHECK(runner.actor_state().col(1).cwiseAbs().maxCoeff() > 0.0f);
  runner.model().params().values() = after_update;
}

TEST_CASE("the inference policy keeps per-env memory and resets it where an episode ended",
          "[rl][recurrent][policy]") {
  const ActorCriticSpec spec = recurrent_spec(MemoryKind::kGru);
  ActorCritic model(spec, 3);
  Normalizer norm(kObs);
  Policy policy(spec, model.params().values(), norm);
  Rng rng(8, 1);
  const Eigen::MatrixXf x = test::random_matrix(kObs, 3 * 2, rng);  // 3 steps, 2 envs
  Eigen::MatrixXf a0, a1, a2;
  policy.act(x.middleCols(0, 2), a0);
  policy.act(x.middleCols(2, 2), a1);
  Mask done = Mask::Zero(2);
  done[0] = 1;
  policy.reset(done);
  policy.act(x.middleCols(4, 2), a2);
  // The same by sequences: env 0 reset before step 2, env 1 carried through.
  std::vector<uint8_t> reset(6, 0);
  reset[4] = 1;
  ActorCritic::Workspace ws;
  Eigen::MatrixXf xn;
  norm.normalize(x, xn);
  const Eigen::MatrixXf mu =
      model.actor_forward(model.params().data(), xn, ws, {2, nullptr, reset.data()});
  CHECK((a0 - mu.middleCols(0, 2)).cwiseAbs().maxCoeff() < 1e-6f);
  CHECK((a1 - mu.middleCols(2, 2)).cwiseAbs().maxCoeff() < 1e-6f);
  CHECK((a2 - mu.middleCols(4, 2)).cwiseAbs().maxCoeff() < 1e-6f);
  CHECK_THROWS_WITH(policy.reset(Mask::Zero(3)), Catch::Contains("3 entries for 2 envs"));
}

TEST_CASE("a recurrent policy round-trips through a checkpoint", "[rl][recurrent][checkpoint]") {
  const ActorCriticSpec spec = recurrent_spec(MemoryKind::kLstm);
  ActorCritic model(spec, 4);
  Normalizer norm(kObs);
  Checkpoint ck;
  write_policy_sections(ck, model, norm);
  const auto file = test::scratch("recurrent_policy.ckpt");
  ck.write(file);
  Policy loaded(file);
  CHECK(loaded.spec().memory == MemoryKind::kLstm);
  CHECK(loaded.spec().memory_hidden == 4);
  Policy direct(spec, model.params().values(), norm);
  Rng rng(2, 2);
  const Eigen::MatrixXf x = test::random_matrix(kObs, 3, rng);
  Eigen::MatrixXf a, b;
  for (int step = 0; step < 3; ++step) {
    loaded.act(x, a);
    direct.act(x, b);
    CHECK(a == b);
  }
  // A feedforward model of the same sizes must not load it.
  ActorCriticSpec ff = spec;
  ff.memory = MemoryKind::kNone;
  ActorCritic other(ff, 4);
  Normalizer n2(kObs);
  CHECK_THROWS_WITH(read_policy_sections(Checkpoint::read(file), other, n2),
                    Catch::Contains("memory lstm"));
  std::filesystem::remove(file);
}
