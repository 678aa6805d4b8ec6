// The evaluation's JSON document, from a result worked out by hand: two episodes, a 0/1 metric
// and a count, two modes. How often each actuator was at its torque limit, for a policy that
// drives one knee past its range.
#include "app/eval_report.hpp"

#include <catch2/catch.hpp>

#include "app/run_config.hpp"

using namespace ogmp;

namespace {

rl::EvalResult two_episodes() {
  rl::EvalResult r;
  r.metric_names = {"success", "contacts"};
  r.metric_kinds = {rl::MetricKind::kSuccess, rl::MetricKind::kCount};
  r.modes = {"reach", "kick"};
  rl::EpisodeRecord a;
  a.env = 0;
  a.length = 4;
  a.ret = 2.5;
  a.metrics = {1, 3};
  a.first_step_in_mode = {0, 2};
  a.final_mode = 1;
  rl::EpisodeRecord b;
  b.env = 1;
  b.length = 2;
  b.ret = 0.5;
  b.metrics = {0, 1};
  b.first_step_in_mode = {0, -1};
  b.final_mode = 0;
  r.episodes = {a, b};
  r.metric_means = {0.5, 2.0};
  r.mean_return = 1.5;
  r.mean_length = 3.0;
  r.transition_counts = Eigen::MatrixXd(2, 2);
  r.transition_counts << 3, 1, 0, 2;
  return r;
}

// Action 0 on every joint but one, driven to `value`.
class OneJointPolicy final : public rl::InferencePolicy {
 public:
  OneJointPolicy(int action_dim, int joint, float value)
      : action_dim_(action_dim), joint_(joint), value_(value) {}
  void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions.setZero(action_dim_, obs.cols());
    actions.row(joint_).setConstant(value_);
  }
  void reset(const rl::Mask&) override {}
  void reset_all() override {}

 private:
  int action_dim_, joint_;
  float value_;
};

}  // namespace

TEST_CASE("an evaluation counts the steps each actuator spends at its torque limit",
          "[app][eval_report][integration]") {
  const Config config = app::task_config("soccer-kick", "berkeley_humanoid", {});
  app::EvalRequest req;
  req.episodes = 3;
  req.seed = 5;
  // LL_KFE (index 3) asked for default - 10 x 0.5 rad, clamped to -2.05: far below its range, so
  // 100 N·m/rad asks for more than its 30 N·m on every step.
  OneJointPolicy policy(12, 3, -10.0f);
  app::ActuatorStats limits;
  app::run_evaluation(config, policy, req, {}, nullptr, &limits);
  REQUIRE(limits.joints.size() == 12);
  CHECK(limits.joints[3] == "LL_KFE");
  CHECK(limits.steps > 0);
  CHECK(limits.share(3) == 1.0);
  CHECK(limits.share(9) < 1.0);  // LR_KFE: asked for its default pose
  const nlohmann::json j = app::actuator_stats_json(limits);
  CHECK(j["joint_at_limit_share"]["LL_KFE"].get<double>() == 1.0);
  CHECK(j["joint_chatter"].size() == 12);
  // The JSON's chatter is the stats' mean per step (the chatter measure itself is checked
  // against a pendulum in tests/engine/pd_stability_test.cpp).
  CHECK(j["joint_chatter"]["LL_KFE"].get<double>() == limits.chatter(3));
  CHECK(limits.chatter(3) == limits.chatter_sum[3] / static_cast<double>(limits.steps));

  // A task without actuators reports none.
  app::ActuatorStats none;
  OneJointPolicy still(2, 0, 0.0f);
  app::run_evaluation(app::task_config("reach-avoid", "", {}), still, req, {}, nullptr, &none);
  CHECK(none.joints.empty());
  CHECK(none.steps == 0);
}

TEST_CASE("the evaluation JSON holds rates, counts, transitions, mode entries and every episode",
          "[app][eval_report]") {
  const nlohmann::json j = app::eval_json(two_episodes(), "soccer-kick", 42);
  CHECK(j["task"] == "soccer-kick");
  CHECK(j["seed"] == 42);
  CHECK(j["episodes"] == 2);
  CHECK(j["mean_return"].get<double>() == 1.5);
  CHECK(j["mean_length"].get<double>() == 3.0);
  // A 0/1 metric is a rate, a count metric ("contacts") a mean per episode.
  CHECK(j["success_rate"].get<double>() == 0.5);
  CHECK(j["avg_contacts"].get<double>() == 2.0);
  CHECK_FALSE(j.contains("contacts_rate"));
  CHECK(j["metrics"]["success"].get<double>() == 0.5);
  CHECK(j["modes"] == nlohmann::json({"reach", "kick"}));
  // Fractions of all 6 steps.
  CHECK(j["transition_counts"] == nlohmann::json({{3.0, 1.0}, {0.0, 2.0}}));
  CHECK(j["transition_matrix"][0][0].get<double>() == Approx(0.5));
  CHECK(j["transition_matrix"][0][1].get<double>() == Approx(1.0 / 6));
  CHECK(j["transition_matrix"][1][1].get<double>() == Approx(1.0 / 3));
  // reach: both episodes from step 0, 4 and 2 steps after; kick: episode 0 from step 2, 2 after.
  const nlohmann::json& reach = j["mode_entries"]["reach"];
  CHECK(reach["episodes"] == 2);
  CHECK(reach["mean_first_step"].get<double>() == 0.0);
  CHECK(reach["mean_steps_after"].get<double>() == 3.0);
  CHECK(reach["ended_in"] == 1);
  const nlohmann::json& kick = j["mode_entries"]["kick"];
  CHECK(kick["episodes"] == 1);
  CHECK(kick["mean_first_step"].get<double>() == 2.0);
  CHECK(kick["mean_steps_after"].get<double>() == 2.0);
  CHECK(kick["ended_in"] == 1);
  REQUIRE(j["per_episode"].size() == 2);
  const nlohmann::json& second = j["per_episode"][1];
  CHECK(second["env"] == 1);
  CHECK(second["length"] == 2);
  CHECK(second["return"].get<double>() == 0.5);
  CHECK(second["success"].get<double>() == 0.0);
  CHECK(second["contacts"].get<double>() == 1.0);
  CHECK(second["first_step_in_mode"]["reach"] == 0);
  CHECK(second["first_step_in_mode"]["kick"].is_null());
  CHECK(second["final_mode"] == "reach");
}

TEST_CASE("a task without modes has no mode entries and empty matrices", "[app][eval_report]") {
  rl::EvalResult r = two_episodes();
  r.modes.clear();
  r.transition_counts = Eigen::MatrixXd();
  for (auto& e : r.episodes) {
    e.first_step_in_mode.clear();
    e.final_mode = -1;
  }
  const nlohmann::json j = app::eval_json(r, "reach-avoid", 1);
  CHECK_FALSE(j.contains("mode_entries"));
  CHECK(j["transition_matrix"].empty());
  CHECK_FALSE(j["per_episode"][0].contains("final_mode"));
}

TEST_CASE("the evaluation JSON says why each episode ended, every cause counted",
          "[app][eval_report]") {
  rl::EvalResult r = two_episodes();
  CHECK_FALSE(app::eval_json(r, "soccer-kick", 42).contains("episodes_ended_by"));  // not said
  r.end_causes = {"time limit", "fall", "rho base z"};
  r.episodes[0].end_cause = 0;
  r.episodes[1].end_cause = 2;
  const std::vector<int> counts = r.end_cause_counts();
  CHECK(counts == std::vector<int>{1, 0, 1});
  const nlohmann::json j = app::eval_json(r, "soccer-kick", 42);
  CHECK(j["episodes_ended_by"] ==
        nlohmann::json({{"time limit", 1}, {"fall", 0}, {"rho base z", 1}}));
  CHECK(j["per_episode"][0]["end_cause"] == "time limit");
  CHECK(j["per_episode"][1]["end_cause"] == "rho base z");
  CHECK_FALSE(j.contains("rho_terminations"));  // the default: evaluated without the bounds
  r.rho_terminations = true;
  CHECK(app::eval_json(r, "soccer-kick", 42)["rho_terminations"] == true);
}

TEST_CASE("end causes split by the mode each episode ended in, with their median lengths",
          "[app][eval_report]") {
  rl::EvalResult r = two_episodes();
  r.end_causes = {"time limit", "fall", "rho base z-"};
  // Five episodes: two falls in reach (lengths 2 and 4), one fall in kick (length 9), one
  // rho cut in kick (length 7), one time limit in kick (length 4).
  rl::EpisodeRecord e = r.episodes[1];
  auto add = [&](int length, int mode, int cause) {
    e.length = length;
    e.final_mode = mode;
    e.end_cause = cause;
    return e;
  };
  r.episodes = {add(2, 0, 1), add(4, 0, 1), add(9, 1, 1), add(7, 1, 2), add(4, 1, 0)};
  const Eigen::MatrixXi by_mode = r.end_causes_by_mode();
  REQUIRE(by_mode.rows() == 3);
  REQUIRE(by_mode.cols() == 2);
  CHECK(by_mode(0, 0) == 0);  // time limit: only in kick
  CHECK(by_mode(0, 1) == 1);
  CHECK(by_mode(1, 0) == 2);  // falls: two in reach, one in kick
  CHECK(by_mode(1, 1) == 1);
  CHECK(by_mode(2, 0) == 0);
  CHECK(by_mode(2, 1) == 1);
  CHECK(by_mode.sum() == 5);
  // Medians: falls {2, 4, 9} -> 4; an even count averages the middle two.
  CHECK(r.end_cause_median_lengths() == std::vector<double>{4.0, 4.0, 7.0});
  r.episodes.push_back(add(5, 0, 2));  // rho: {7, 5} -> 6
  CHECK(r.end_cause_median_lengths()[2] == 6.0);

  const nlohmann::json j = app::eval_json(r, "soccer-kick", 42);
  CHECK(j["episodes_ended_by_mode"]["fall"] == nlohmann::json({{"reach", 2}, {"kick", 1}}));
  CHECK(j["episodes_ended_by_mode"]["rho base z-"] == nlohmann::json({{"reach", 1}, {"kick", 1}}));
  CHECK(j["end_cause_median_length"]["fall"].get<double>() == 4.0);

  // A cause that ended nothing has no median; a task without modes has no split.
  r.end_causes.push_back("unstable");
  CHECK(app::eval_json(r, "soccer-kick", 42)["end_cause_median_length"]["unstable"].is_null());
  r.modes.clear();
  CHECK(r.end_causes_by_mode().size() == 0);
  CHECK_FALSE(app::eval_json(r, "soccer-kick", 42).contains("episodes_ended_by_mode"));
}

TEST_CASE("the evaluation request comes from [eval]", "[app][eval_report]") {
  Config c = Config::from_string("[eval]\nepisodes = 12\nseed = 3\n", "test");
  const app::EvalRequest req = app::eval_request_from(c);
  CHECK(req.episodes == 12);
  CHECK(req.seed == 3);
}
