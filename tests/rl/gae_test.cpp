#include "rl/gae.hpp"

#include <catch2/catch.hpp>

using namespace ogmp::rl;

TEST_CASE("GAE matches a hand-computed example with an episode end", "[rl][gae]") {
  RolloutBuffer b(3, 1, 1, 1);
  b.rewards << 1.0f, 2.0f, 3.0f;
  b.values << 0.5f, 1.0f, 1.5f;
  b.dones << 0, 1, 0;
  b.last_values << 2.0f;
  compute_advantages(b, 0.9f, 0.8f);
  // t=2: delta = 3 + 0.9*2 - 1.5 = 3.3
  // t=1: done, delta = 2 - 1 = 1.0, no bootstrap past the end
  // t=0: delta = 1 + 0.9*1 - 0.5 = 1.4, A = 1.4 + 0.9*0.8*1.0 = 2.12
  CHECK(b.advantages[2] == Approx(3.3f));
  CHECK(b.advantages[1] == Approx(1.0f));
  CHECK(b.advantages[0] == Approx(2.12f));
  CHECK(b.returns[0] == Approx(2.62f));
  CHECK(b.returns[1] == Approx(2.0f));
  CHECK(b.returns[2] == Approx(4.8f));

  normalize_advantages(b);
  CHECK(b.advantages.mean() == Approx(0.0f).margin(1e-6));
  const double var = (b.advantages.array() - b.advantages.mean()).square().sum() / 2.0;  // unbiased
  CHECK(var == Approx(1.0).epsilon(1e-5));
}

TEST_CASE("GAE keeps envs separate", "[rl][gae]") {
  RolloutBuffer b(2, 2, 1, 1);
  // index = t * N + e
  b.rewards << 1.0f, 0.0f, 1.0f, 0.0f;
  b.values.setZero();
  b.dones.setZero();
  b.last_values << 0.0f, 10.0f;
  compute_advantages(b, 0.5f, 1.0f);
  CHECK(b.advantages[b.index(1, 0)] == Approx(1.0f));
  CHECK(b.advantages[b.index(0, 0)] == Approx(1.5f));
  CHECK(b.advantages[b.index(1, 1)] == Approx(5.0f));
  CHECK(b.advantages[b.index(0, 1)] == Approx(2.5f));
}

#include "rl/evaluation.hpp"

TEST_CASE("transition probabilities normalise over all steps", "[rl][metrics]") {
  ogmp::rl::EvalResult r;
  r.transition_counts = Eigen::MatrixXd::Zero(3, 3);
  r.transition_counts(0, 0) =
      90;  // 90 reach steps, 1 jump to manipulate, 8 manipulate steps, 1 jump to detach
  r.transition_counts(0, 1) = 1;
  r.transition_counts(1, 1) = 8;
  r.transition_counts(1, 2) = 1;
  const Eigen::MatrixXd p = r.transition_probabilities();
  CHECK(p(0, 0) == Approx(0.9));
  CHECK(p(0, 1) == Approx(0.01));
  CHECK(p(1, 2) == Approx(0.01));
  CHECK(p.sum() == Approx(1.0));
  r.metric_names = {"success", "contacts"};
  r.metric_means = {0.98, 9.76};
  CHECK(r.metric("contacts") == Approx(9.76));
  CHECK_THROWS(r.metric("falls"));
}
