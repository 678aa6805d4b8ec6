#include "rl/ppo.hpp"

#include <tbb/global_control.h>

#include <catch2/catch.hpp>

#include "rl/gaussian.hpp"
#include "rl/onednn_gemm.hpp"
#include "tests/rl/gradient_check.hpp"
#include "tests/support/learner_settings.hpp"

using namespace ogmp;
using namespace ogmp::rl;

namespace {

struct Fixture {
  ActorCriticSpec spec;
  std::unique_ptr<ActorCritic> model;
  std::unique_ptr<RolloutBuffer> buffer;
  std::vector<Eigen::Index> indices;

  explicit Fixture(const LearnerProducts& products = {}) {
    spec.products = products;
    spec.obs_dim = 3;
    spec.action_dim = 2;
    spec.actor_hidden = {6};
    spec.critic_hidden = {5};
    spec.init_noise_std = 0.7f;
    model = std::make_unique<ActorCritic>(spec, 11);
    buffer = std::make_unique<RolloutBuffer>(3, 4, 3, 2);
    Rng rng(5, 5);
    RolloutBuffer& b = *buffer;
    for (Eigen::Index i = 0; i < b.obs.size(); ++i) b.obs.data()[i] = rng.normal();
    b.log_std = model->log_std(model->params().data());
    ActorCritic::Workspace ws;
    const Eigen::MatrixXf mu = model->actor_forward(model->params().data(), b.obs, ws);
    const Eigen::MatrixXf v = model->critic_forward(model->params().data(), b.obs, ws);
    for (Eigen::Index i = 0; i < b.size(); ++i) {
      for (int a = 0; a < 2; ++a) b.actions(a, i) = mu(a, i) + 0.7f * rng.normal();
      b.mu.col(i) = mu.col(i) + 0.05f * Eigen::Vector2f(rng.normal(), rng.normal());
      b.advantages[i] = rng.normal();
      b.returns[i] = v(0, i) + rng.normal();
      // Old values near the new ones for some samples, far (clipped branch) for others.
      b.values[i] = v(0, i) + (i % 3 == 0 ? 0.8f : 0.05f * rng.normal());
    }
    Eigen::VectorXf lp;
    gaussian_log_prob(b.actions, mu, b.log_std, lp);
    for (Eigen::Index i = 0; i < b.size(); ++i) {
      // Ratios near 1 (inside the clip range) and, every fourth sample, far outside it.
      b.log_prob[i] = lp[i] + (i % 4 == 1 ? -1.0f : 0.05f * rng.normal());
    }
    for (Eigen::Index i = 0; i < b.size(); ++i) indices.push_back(i);
  }
};

void check_ppo_gradient(const LearnerProducts& products) {
  Fixture f(products);
  PpoConfig cfg = test::test_ppo_config();
  cfg.entropy_coef = 0.01f;
  cfg.chunk_size = 5;  // several chunks, exercising the reduction
  Ppo ppo(*f.model, cfg, 1);
  Eigen::VectorXf grad, scratch;
  const PpoLosses l = ppo.minibatch_gradient(*f.buffer, f.indices.data(),
                                             static_cast<Eigen::Index>(f.indices.size()), grad);
  CHECK(l.clip_fraction > 0.0);
  auto loss = [&] {
    return ppo
        .minibatch_gradient(*f.buffer, f.indices.data(),
                            static_cast<Eigen::Index>(f.indices.size()), scratch)
        .total;
  };
  test::check_gradient(f.model->params().values(), loss, grad, 1e-2, 2e-2);
}

void check_thread_independence(const LearnerProducts& products) {
  PpoConfig cfg = test::test_ppo_config();
  cfg.chunk_size = 2;
  Eigen::VectorXf g1, g2;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    Fixture f(products);
    Ppo ppo(*f.model, cfg, 1);
    ppo.minibatch_gradient(*f.buffer, f.indices.data(), static_cast<Eigen::Index>(f.indices.size()),
                           g1);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    Fixture f(products);
    Ppo ppo(*f.model, cfg, 1);
    ppo.minibatch_gradient(*f.buffer, f.indices.data(), static_cast<Eigen::Index>(f.indices.size()),
                           g2);
  }
  REQUIRE(g1.size() == g2.size());
  CHECK(std::memcmp(g1.data(), g2.data(), sizeof(float) * static_cast<size_t>(g1.size())) == 0);
}

}  // namespace

TEST_CASE("PPO loss gradient matches finite differences", "[rl][ppo]") {
  check_ppo_gradient({});
}

TEST_CASE("PPO gradients do not depend on the thread count", "[rl][ppo][determinism]") {
  check_thread_independence({});
}

TEST_CASE(
    "PPO on the oneDNN path: gradients match finite differences (f32), and no precision "
    "depends on the thread count",
    "[rl][ppo][onednn][determinism]") {
  if (!onednn_built()) return;
  check_ppo_gradient({GemmBackend::kOnednn, Precision::kFp32});
  check_thread_independence({GemmBackend::kOnednn, Precision::kFp32});
  check_thread_independence({GemmBackend::kOnednn, Precision::kBf16});
}

TEST_CASE("adaptive learning rate follows rsl_rl's rule", "[rl][ppo]") {
  PpoConfig cfg = test::test_ppo_config();
  cfg.desired_kl = 0.01f;
  CHECK(Ppo::adapt_learning_rate(1e-3f, 0.03, cfg) == Approx(1e-3 / 1.5));
  CHECK(Ppo::adapt_learning_rate(1e-3f, 0.004, cfg) == Approx(1.5e-3));
  CHECK(Ppo::adapt_learning_rate(1e-3f, 0.01, cfg) == Approx(1e-3));
  CHECK(Ppo::adapt_learning_rate(1e-3f, 0.0, cfg) == Approx(1e-3));    // KL exactly 0: no change
  CHECK(Ppo::adapt_learning_rate(1.2e-5f, 1.0, cfg) == Approx(1e-5));  // floor
  CHECK(Ppo::adapt_learning_rate(9e-3f, 1e-4, cfg) == Approx(1e-2));   // cap
}

TEST_CASE("gradient clipping bounds the global norm", "[rl][ppo]") {
  Eigen::VectorXf g(2);
  g << 3.0f, 4.0f;
  CHECK(clip_grad_norm(g, 1.0f) == Approx(5.0f));
  CHECK(g.norm() == Approx(1.0f).epsilon(1e-5));
  Eigen::VectorXf small(2);
  small << 0.3f, 0.4f;
  clip_grad_norm(small, 1.0f);
  CHECK(small[0] == 0.3f);
}

TEST_CASE("an update moves the policy toward positive advantages", "[rl][ppo]") {
  Fixture f;
  RolloutBuffer& b = *f.buffer;
  // Advantage +1 where action dim 0 exceeds the mean, -1 otherwise: the mean of dim 0 should rise.
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    b.advantages[i] = b.actions(0, i) > b.mu(0, i) ? 1.0f : -1.0f;
    b.values[i] = b.returns[i];
  }
  b.mu = f.model->actor_forward(f.model->params().data(), b.obs,
                                *std::make_unique<ActorCritic::Workspace>());
  Eigen::VectorXf lp;
  gaussian_log_prob(b.actions, b.mu, b.log_std, lp);
  b.log_prob = lp;
  PpoConfig cfg = test::test_ppo_config();
  cfg.adaptive_lr = false;
  cfg.learning_rate = 1e-2f;
  cfg.num_mini_batches = 2;
  Ppo ppo(*f.model, cfg, 3);
  ActorCritic::Workspace ws;
  const Eigen::MatrixXf before = f.model->actor_forward(f.model->params().data(), b.obs, ws);
  ppo.update(b);
  const Eigen::MatrixXf after = f.model->actor_forward(f.model->params().data(), b.obs, ws);
  CHECK((after.row(0) - before.row(0)).mean() > 0.0f);
}
