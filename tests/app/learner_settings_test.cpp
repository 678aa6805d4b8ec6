// The learner's and the evaluation's config readers refuse values out of range, naming the key:
// sizes that would overflow an int, and reals that a float cannot hold (they became inf).
#include "app/learner_settings.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "app/eval_report.hpp"
#include "tasks/task_factory.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

void refused(const std::string& assignment, const std::string& key, const std::string& what) {
  INFO(assignment);
  Config c = tasks::load_task_config("reach-avoid");
  c.set(assignment);
  const auto read_all = [&] {
    app::policy_spec_from(c, 4, 2);
    app::ppo_config_from(c);
    app::runner_config_from(c);
    app::train_settings_from(c);
    app::eval_request_from(c);
  };
  CHECK_THROWS_WITH(read_all(), Contains("'" + key + "'") && Contains(what));
}

}  // namespace

TEST_CASE("the task defaults pass the learner and evaluation readers", "[app][config]") {
  const Config c = tasks::load_task_config("reach-avoid");
  CHECK(app::train_settings_from(c).checkpoint_every == 50);
  CHECK(app::eval_request_from(c).episodes == 1000);
}

TEST_CASE("learner and evaluation values out of range are refused with the key",
          "[app][config][bad_input]") {
  refused("train.checkpoint_every=4294967298", "train.checkpoint_every", "must be at most");
  refused("train.checkpoint_every=0", "train.checkpoint_every", "must be at least 1");
  refused("eval.episodes=4294967298", "eval.episodes", "must be at most");
  refused("eval.episodes=0", "eval.episodes", "must be at least 1");
  refused("policy.actor_hidden=[4294967298]", "policy.actor_hidden", "must be at most 1048576");
  refused("policy.critic_hidden=[0]", "policy.critic_hidden", "must be at least 1");
  refused("policy.init_noise_std=1e300", "policy.init_noise_std", "must be at most 100");
  refused("ppo.desired_kl=1e300", "ppo.desired_kl", "must be at most 10");
  refused("ppo.value_loss_coef=1e300", "ppo.value_loss_coef", "must be at most 1e+06");
  refused("ppo.entropy_coef=1e300", "ppo.entropy_coef", "must be at most 1000");
  refused("ppo.max_grad_norm=1e300", "ppo.max_grad_norm", "must be at most 1e+06");
  refused("train.seed=-1", "train.seed", "must be at least 0");
}
