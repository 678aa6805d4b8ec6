#include "tasks/reach_avoid/reach_avoid_env.hpp"

#include <catch2/catch.hpp>

#include "common/config.hpp"
#include "common/error.hpp"

using namespace ogmp;
using tasks::ReachAvoidEnv;
using tasks::ReachAvoidSettings;

namespace {

int term(const char* name) {
  return tasks::term_index(tasks::reach_avoid::kRewardTerms, name);
}
int metric(const char* name) {
  return tasks::term_index(tasks::reach_avoid::kEpisodeMetrics, name);
}

ReachAvoidSettings default_settings(int envs) {
  const Config c =
      Config::from_file(std::string(OGMP_SOURCE_DIR) + "/assets/tasks/reach-avoid.toml");
  ReachAvoidSettings s = ReachAvoidSettings::from_config(c);
  s.num_envs = envs;
  return s;
}

// A PD controller on the oracle's reference: where the reference will be next step.
Eigen::MatrixXf track_reference(const ReachAvoidEnv& env, const ReachAvoidSettings& s) {
  const int n = env.spec().num_envs;
  Eigen::MatrixXf a(2, n);
  const auto& oracle = env.oracle();
  for (int e = 0; e < n; ++e) {
    const int k = std::min(oracle.automaton().phase()[e] + 1, s.oracle.horizon_steps);
    const Eigen::Vector4f ref = oracle.window().at(e, k);
    const Eigen::Vector2f u = 25.0f * (ref.head<2>() - env.position().col(e)) +
                              8.0f * (ref.tail<2>() - env.velocity().col(e));
    a.col(e) = u / s.max_accel;
  }
  return a;
}

}  // namespace

// The oracle is coarse (paper §III): it must solve the task when tracked closely. With the
// training default delta = 0.6 m a head-on approach at 1 m/s cannot turn in time under the
// 3 m/s^2 bound, so the tracking check uses delta = 1 m; the policy learns to anticipate.
TEST_CASE("reach-avoid: a controller tracking the oracle solves the task", "[reach_avoid]") {
  ReachAvoidSettings s = default_settings(500);
  s.oracle.avoid_distance = 1.0f;
  ReachAvoidEnv env(s);
  env.set_evaluation(true);
  env.reset(7);
  std::vector<int> done(500, 0);
  int successes = 0, collisions = 0, avoid_steps = 0, steps = 0;
  for (int t = 0; t < s.max_episode_steps; ++t) {
    env.step(track_reference(env, s));
    const auto& b = env.batch();
    for (int e = 0; e < 500; ++e) {
      if (done[e]) continue;
      ++steps;
      avoid_steps += b.mode_from[e] == 1;
      if (b.terminated[e] || b.truncated[e]) {
        done[e] = 1;
        successes += b.episode_metrics(metric("success"), e) > 0.5f;
        collisions += b.episode_metrics(metric("collision"), e) > 0.5f;
      }
    }
  }
  INFO("successes " << successes << " collisions " << collisions << " avoid steps " << avoid_steps
                    << "/" << steps);
  CHECK(successes >= 490);
  CHECK(collisions == 0);
}

TEST_CASE("reach-avoid: rewards, terminations and metrics by hand", "[reach_avoid]") {
  ReachAvoidSettings s = default_settings(3);
  s.random_initial_episode_length = false;
  ReachAvoidEnv env(s);
  env.reset(1);
  // env 0: free path, standing still; env 1: starts next to the obstacle (collision after a step);
  // env 2: placed so that a push leaves the rho bound.
  env.place(0, {0, 0}, {0, 5}, {4, 0});
  env.place(1, {0, 0}, {0.2f, 0}, {4, 0});
  env.place(2, {0, 0}, {0, 5}, {4, 0});
  Eigen::MatrixXf a = Eigen::MatrixXf::Zero(2, 3);
  a(1, 2) = 1.0f;  // 3 m/s^2 sideways
  env.step(a);
  const auto& b = env.batch();
  // env 0 stayed at the origin; the reference moved 0.1 m toward the goal at 1 m/s.
  CHECK(b.reward_terms(term("tracking_position"), 0) ==
        Approx(s.weights[term("tracking_position")] * std::exp(-s.position_scale * 0.1)));
  CHECK(s.weights[term("tracking_position")] == 0.5f);
  CHECK(s.position_scale == 5.0f);
  CHECK(b.reward_terms(term("tracking_velocity"), 0) == Approx(0.5 * std::exp(-1.0 * 1.0)));
  CHECK(b.reward_terms(term("preference"), 0) == 0.0f);
  CHECK(b.reward[0] == Approx(b.reward_terms.col(0).sum()));
  CHECK(b.terminated[0] == 0);
  CHECK(b.truncated[0] == 0);
  // env 1 is 0.2 m from the obstacle: a collision, episode over, metrics written, env reset.
  CHECK(b.terminated[1] == 1);
  CHECK(b.episode_metrics(metric("collision"), 1) == 1.0f);
  CHECK(env.spec().end_causes.at(static_cast<size_t>(b.end_cause[1])) == "collision");
  CHECK(b.episode_metrics(metric("success"), 1) == 0.0f);
  // env 2 moved 0.015 m sideways: inside the bound, still running.
  CHECK(b.terminated[2] == 0);
  CHECK(env.position()(1, 2) == Approx(0.5 * 3.0 * 0.01));
  CHECK(env.velocity()(1, 2) == Approx(0.3f));
  // Observation layout: position, velocity, obstacle - robot, goal - robot, phase sin/cos.
  CHECK(b.obs(7, 2) == Approx(-0.015f));
  CHECK(b.obs(6, 0) == Approx(4.0f));
  CHECK(b.obs(8, 0) == Approx(std::sin(2 * M_PI * 1 / 10)).margin(1e-6));

  // Keep pushing env 2 sideways until the 1 m rho bound ends the episode.
  int steps = 1;
  while (!env.batch().terminated[2] && steps < 20) {
    env.step(a);
    ++steps;
  }
  CHECK(env.batch().terminated[2] == 1);
  CHECK(env.batch().episode_metrics(metric("rho_terminated"), 2) == 1.0f);
  // Env 2 ended by the bound on y (pushed along +y).
  const auto& causes = env.spec().end_causes;
  CHECK(causes == std::vector<std::string>{"time limit", "collision", "rho x", "rho y"});
  CHECK(causes.at(static_cast<size_t>(env.batch().end_cause[2])) == "rho y");
}

TEST_CASE("reach-avoid: preference penalty after falling back to avoid",
          "[reach_avoid][preference]") {
  ReachAvoidSettings s = default_settings(1);
  s.random_initial_episode_length = false;
  ReachAvoidEnv env(s);
  env.reset(1);
  env.place(0, {0, 0}, {0.75f, 0.0f}, {4, 0});  // 0.75 m from the obstacle: reach (delta 0.6)
  Eigen::MatrixXf a = Eigen::MatrixXf::Zero(2, 1);
  a(0, 0) = 1.0f;
  env.step(a);  // moves 0.015 m closer: still reach
  CHECK(env.batch().reward_terms(term("preference"), 0) == 0.0f);
  int guard = 0;
  while (env.batch().mode_to[0] != 1 && guard++ < 10) env.step(a);
  REQUIRE(env.batch().mode_to[0] == 1);  // switched to avoid
  env.step(Eigen::MatrixXf::Zero(2, 1));
  CHECK(env.batch().mode_from[0] == 1);
  CHECK(env.batch().reward_terms(term("preference"), 0) == Approx(-5.0f));
}

TEST_CASE("reach-avoid: a non-finite action is refused with the env named",
          "[reach_avoid][bad_input]") {
  ReachAvoidEnv env(default_settings(4));
  env.reset(1);
  Eigen::MatrixXf a = Eigen::MatrixXf::Zero(2, 4);
  a(1, 3) = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(env.step(a), Catch::Matchers::Contains("env 3") &&
                                     Catch::Matchers::Contains("non-finite action"));
}

TEST_CASE("reach-avoid: bad settings are named", "[reach_avoid][bad_input]") {
  Config c = Config::from_file(std::string(OGMP_SOURCE_DIR) + "/assets/tasks/reach-avoid.toml");
  c.set("env.goal_distance=[5.0, 4.0]");
  CHECK_THROWS_WITH(ReachAvoidSettings::from_config(c),
                    Catch::Matchers::Contains("env.goal_distance"));
  Config d = Config::from_file(std::string(OGMP_SOURCE_DIR) + "/assets/tasks/reach-avoid.toml");
  d.set("termination.rho=[1.0]");
  CHECK_THROWS_WITH(ReachAvoidSettings::from_config(d),
                    Catch::Matchers::Contains("termination.rho"));
  Config e = Config::from_file(std::string(OGMP_SOURCE_DIR) + "/assets/tasks/reach-avoid.toml");
  e.set("env.num_envs=0");
  CHECK_THROWS_WITH(
      ReachAvoidSettings::from_config(e),
      Catch::Matchers::Contains("env.num_envs") && Catch::Matchers::Contains("at least 1"));
}

TEST_CASE("reach-avoid: overflowing and out-of-range values are refused with the key",
          "[reach_avoid][bad_input]") {
  const auto refused = [](const std::string& assignment, const std::string& key,
                          const std::string& what) {
    INFO(assignment);
    Config c = Config::from_file(std::string(OGMP_SOURCE_DIR) + "/assets/tasks/reach-avoid.toml");
    c.set(assignment);
    CHECK_THROWS_WITH(
        ReachAvoidSettings::from_config(c),
        Catch::Matchers::Contains("'" + key + "'") && Catch::Matchers::Contains(what));
  };
  // 1e300 s would overflow the int step count.
  refused("env.episode_length_s=1e300", "env.episode_length_s", "must be at most 3600");
  refused("oracle.reach_rank=4294967298", "oracle.reach_rank", "must be at most 1000");
  refused("oracle.avoid_rank=-1", "oracle.avoid_rank", "must be at least 0");
  // Beyond float's range these became inf.
  refused("env.max_accel=1e300", "env.max_accel", "must be at most 1000");
  refused("oracle.speed=1e39", "oracle.speed", "must be at most 1000");
  refused("reward.position_scale=1e300", "reward.position_scale", "must be at most 1e+06");
  refused("reward.preference_weight=1e300", "reward.preference_weight", "must be at most 1e+06");
  refused("env.goal_distance=[1, 1e300]", "env.goal_distance", "<= max <= 1000");
  refused("termination.rho=[1e300, 1]", "termination.rho", "at most 1000");
}
