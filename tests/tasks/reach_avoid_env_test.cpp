#include "tasks/reach_avoid/reach_avoid_env.hpp"

#include <catch2/catch.hpp>

#include "common/config.hpp"
#include "common/error.hpp"

using namespace ogmp;
using tasks::ReachAvoidEnv;
using tasks::ReachAvoidSettings;

namespace {

ReachAvoidSettings default_settings(int envs) {
  const Config c = Config::from_file(std::string(OGMP_SOURCE_DIR) + "/assets/tasks/reach-avoid.toml");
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
    const Eigen::Vector2f u = 4.0f * (ref.head<2>() - env.position().col(e)) + 2.0f * (ref.tail<2>() - env.velocity().col(e));
    a.col(e) = u / s.max_accel;
  }
  return a;
}

}  // namespace

TEST_CASE("reach-avoid: a controller tracking the oracle solves the task", "[reach_avoid]") {
  ReachAvoidSettings s = default_settings(500);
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
        successes += b.episode_metrics(ReachAvoidEnv::kSuccess, e) > 0.5f;
        collisions += b.episode_metrics(ReachAvoidEnv::kCollision, e) > 0.5f;
      }
    }
  }
  INFO("successes " << successes << " collisions " << collisions << " avoid steps " << avoid_steps << "/" << steps);
  CHECK(successes >= 490);
  CHECK(collisions == 0);
}
