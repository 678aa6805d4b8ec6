// The multi-policy controller on a scripted sequence of modes: each env's action is the policy
// of its current mode, a policy takes an env over from a zero memory, and an episode's end
// starts every policy afresh. Expectations come from running each policy alone.
#include "rl/mode_switched_policy.hpp"

#include <catch2/catch.hpp>

#include "rl/actor_critic.hpp"
#include "rl/normalizer.hpp"

using namespace ogmp::rl;

namespace {

ActorCriticSpec lstm_spec() {
  ActorCriticSpec s;
  s.obs_dim = 3;
  s.action_dim = 2;
  s.actor_hidden = {4};
  s.critic_hidden = {4};
  s.init_noise_std = 1.0f;
  s.memory = MemoryKind::kLstm;
  s.memory_hidden = 5;
  return s;
}

std::unique_ptr<Policy> make_policy(uint64_t seed) {
  const ActorCriticSpec s = lstm_spec();
  ActorCritic model(s, seed);
  return std::make_unique<Policy>(s, model.params().values(), Normalizer(s.obs_dim));
}

StepBatch batch_with(const Eigen::MatrixXf& obs, std::initializer_list<int> modes) {
  StepBatch b;
  b.obs = obs;
  b.mode = Eigen::ArrayXi(static_cast<Eigen::Index>(modes.size()));
  int e = 0;
  for (int m : modes) b.mode[e++] = m;
  return b;
}

// One policy's action for one env's column after it saw `history` (oldest first) from a zero
// memory.
Eigen::VectorXf alone(uint64_t seed, const std::vector<Eigen::VectorXf>& history) {
  auto p = make_policy(seed);
  Eigen::MatrixXf a;
  for (const auto& o : history) p->act(Eigen::MatrixXf(o), a);
  return a.col(0);
}

}  // namespace

TEST_CASE("the multi-policy controller acts with the current mode's policy", "[rl][multi_policy]") {
  std::vector<std::unique_ptr<Policy>> ps;
  ps.push_back(make_policy(11));
  ps.push_back(make_policy(22));
  ModeSwitchedPolicy c(std::move(ps));
  REQUIRE(c.num_modes() == 2);

  const Eigen::MatrixXf o0 = Eigen::MatrixXf::Random(3, 2), o1 = Eigen::MatrixXf::Random(3, 2),
                        o2 = Eigen::MatrixXf::Random(3, 2);
  Eigen::MatrixXf a;
  // Step 0: env 0 in mode 0, env 1 in mode 1; both start from zero memories.
  c.act(batch_with(o0, {0, 1}), a);
  CHECK(a.col(0).isApprox(alone(11, {o0.col(0)})));
  CHECK(a.col(1).isApprox(alone(22, {o0.col(1)})));
  // Step 1: env 0 stays (its policy continues its memory), env 1 switches to mode 0: policy 0
  // takes it over from a zero memory although it saw env 1's step-0 observation.
  c.act(batch_with(o1, {0, 0}), a);
  CHECK(a.col(0).isApprox(alone(11, {o0.col(0), o1.col(0)})));
  CHECK(a.col(1).isApprox(alone(11, {o1.col(1)})));
  // Env 0's episode ends; its next episode starts from zero memories in every policy.
  Mask done(2);
  done << 1, 0;
  c.reset(done);
  c.act(batch_with(o2, {0, 0}), a);
  CHECK(a.col(0).isApprox(alone(11, {o2.col(0)})));
  CHECK(a.col(1).isApprox(alone(11, {o1.col(1), o2.col(1)})));
  CHECK(c.steps_per_mode() == std::vector<long long>{5, 1});
}

TEST_CASE("the multi-policy controller refuses what it cannot run", "[rl][multi_policy]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(ModeSwitchedPolicy({}), Contains("no policies"));
  {
    std::vector<std::unique_ptr<Policy>> ps;
    ps.push_back(make_policy(1));
    ps.push_back(nullptr);
    CHECK_THROWS_WITH(ModeSwitchedPolicy(std::move(ps)), Contains("no policy for mode 1"));
  }
  {
    std::vector<std::unique_ptr<Policy>> ps;
    ps.push_back(make_policy(1));
    ActorCriticSpec other = lstm_spec();
    other.action_dim = 4;
    ps.push_back(
        std::make_unique<Policy>(other, ActorCritic(other, 2).params().values(), Normalizer(3)));
    CHECK_THROWS_WITH(ModeSwitchedPolicy(std::move(ps)),
                      Contains("mode 1") && Contains("4 actions"));
  }
  std::vector<std::unique_ptr<Policy>> ps;
  ps.push_back(make_policy(1));
  ModeSwitchedPolicy c(std::move(ps));
  Eigen::MatrixXf a;
  CHECK_THROWS_WITH(c.act(batch_with(Eigen::MatrixXf::Zero(3, 2), {0, 2}), a),
                    Contains("env 1") && Contains("mode 2"));
  StepBatch no_modes;
  no_modes.obs = Eigen::MatrixXf::Zero(3, 2);
  CHECK_THROWS_WITH(c.act(no_modes, a), Contains("no current mode"));
}
