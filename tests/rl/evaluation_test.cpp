// Evaluation bookkeeping on a scripted env: episode lengths, metrics, the transition counts and
// when each episode first entered each mode, all known by hand.
#include "rl/evaluation.hpp"

#include <catch2/catch.hpp>

#include "rl/actor_critic.hpp"
#include "rl/normalizer.hpp"
#include "rl/policy.hpp"
#include "tests/support/learner_settings.hpp"
#include "tests/support/scripted_env.hpp"

using namespace ogmp::rl;

namespace {

// A one-input, one-action policy: the scripted envs ignore its actions.
Policy tiny_policy() {
  ActorCriticSpec spec;
  spec.obs_dim = 1;
  spec.action_dim = 1;
  spec.actor_hidden = {2};
  spec.critic_hidden = {2};
  spec.init_noise_std = 1.0f;
  ActorCritic model(spec, 1);
  return Policy(spec, model.params().values(), Normalizer(1));
}

// Two envs with three modes. Env 0: reach for steps 0-1, jumps to manipulate during step 1,
// to detach during step 3, and ends (terminated) after step 5. Env 1: reach throughout,
// truncated after step 3; its second episode is not counted.
class ScriptedModesEnv final : public ogmp::test::ScriptedEnv {
 public:
  ScriptedModesEnv() : ScriptedEnv(2, 6, {"success"}, {"reach", "manipulate", "detach"}) {}
  void step(const Eigen::MatrixXf&) override {
    static const int from0[] = {0, 0, 1, 1, 2, 2}, to0[] = {0, 1, 1, 2, 2, 2};
    const int t = t_ % 6;
    batch_.mode_from[0] = from0[t];
    batch_.mode_to[0] = to0[t];
    batch_.terminated[0] = t == 5;
    batch_.episode_metrics(0, 0) = t == 5 ? 1.0f : 0.0f;
    batch_.truncated[1] = t_ % 4 == 3;
    batch_.episode_metrics(0, 1) = 0.0f;
    ++t_;
  }
};

}  // namespace

TEST_CASE("evaluation records when each episode first entered each mode", "[rl][metrics]") {
  ScriptedModesEnv env;
  Policy policy = tiny_policy();
  const EvalResult r = evaluate(env, policy, 7);

  REQUIRE(r.episodes.size() == 2);
  CHECK(r.episodes[0].length == 6);
  CHECK(r.episodes[1].length == 4);
  CHECK(r.episodes[0].ret == Approx(6.0));
  CHECK(r.metric("success") == Approx(0.5));
  CHECK(r.episodes[0].first_step_in_mode == std::vector<int>{0, 2, 4});
  CHECK(r.episodes[1].first_step_in_mode == std::vector<int>{0, -1, -1});
  CHECK(r.episodes[0].final_mode == 2);
  CHECK(r.episodes[1].final_mode == 0);
  // 2 + 4 reach->reach steps, one jump each, 1 manipulate step, 2 detach steps.
  CHECK(r.transition_counts(0, 0) == 5);
  CHECK(r.transition_counts(0, 1) == 1);
  CHECK(r.transition_counts(1, 1) == 1);
  CHECK(r.transition_counts(1, 2) == 1);
  CHECK(r.transition_counts(2, 2) == 2);
  CHECK(r.transition_counts.sum() == 10);

  const auto entries = r.mode_entries();
  REQUIRE(entries.size() == 3);
  CHECK(entries[0].episodes == 2);
  CHECK(entries[0].first_step == 0.0);
  CHECK(entries[0].steps_after == Approx(5.0));  // (6 + 4) / 2
  CHECK(entries[1].episodes == 1);
  CHECK(entries[1].first_step == 2.0);
  CHECK(entries[1].steps_after == 4.0);
  CHECK(entries[2].episodes == 1);
  CHECK(entries[2].steps_after == 2.0);
  CHECK(entries[0].ended_in == 1);
  CHECK(entries[1].ended_in == 0);
  CHECK(entries[2].ended_in == 1);
}

namespace {

// One trace row holding 10 * env + the step count: the start trace is the first step's value.
class TracedEnv final : public ogmp::test::ScriptedEnv {
 public:
  TracedEnv() : ScriptedEnv(2, 3, {"success"}) {
    spec_.trace_names = {"step_mark"};
    batch_.trace = Eigen::MatrixXf::Zero(1, 2);
  }
  void step(const Eigen::MatrixXf&) override {
    for (int e = 0; e < 2; ++e) batch_.trace(0, e) = static_cast<float>(10 * e + t_);
    batch_.truncated.setConstant(t_ % 3 == 2);
    ++t_;
  }
};

}  // namespace

TEST_CASE("evaluation keeps each episode's trace after its first and its last step",
          "[rl][metrics]") {
  TracedEnv env;
  Policy policy = tiny_policy();
  const EvalResult r = evaluate(env, policy, 3);
  CHECK(r.trace_names == std::vector<std::string>{"step_mark"});
  REQUIRE(r.episodes.size() == 2);
  CHECK(r.episodes[0].start_trace == std::vector<float>{0.0f});
  CHECK(r.episodes[1].start_trace == std::vector<float>{10.0f});
  CHECK(r.episodes[1].length == 3);
  // The episodes end on the third step (t = 2), before the next episode's first writes over it.
  CHECK(r.episodes[0].end_trace == std::vector<float>{2.0f});
  CHECK(r.episodes[1].end_trace == std::vector<float>{12.0f});
  // The same values by name, as the report reads them; a name the trace lacks gives none.
  using Values = std::vector<std::vector<double>>;
  CHECK(r.trace_values({"step_mark"}, &EpisodeRecord::end_trace) == Values{{2.0}, {12.0}});
  CHECK(r.trace_values({"step_mark"}, &EpisodeRecord::start_trace) == Values{{0.0}, {10.0}});
  CHECK(r.trace_values({"step_mark", "base_z"}, &EpisodeRecord::end_trace).empty());
}
