// The training logs' episode bookkeeping on a hand-written sequence of steps.
#include "rl/episode_statistics.hpp"

#include <catch2/catch.hpp>

using namespace ogmp::rl;

namespace {

StepBatch batch(float r0, float r1, bool done0, bool done1, float m0 = 0, float m1 = 0) {
  StepBatch b;
  b.reward = Eigen::VectorXf(2);
  b.reward << r0, r1;
  b.reward_terms = b.reward.transpose();
  b.terminated = Mask::Zero(2);
  b.truncated = Mask::Zero(2);
  b.terminated[0] = done0;
  b.truncated[1] = done1;  // a time-out ends an episode just as a termination does
  b.episode_metrics = Eigen::MatrixXf(1, 2);
  b.episode_metrics << m0, m1;
  return b;
}

EnvSpec spec() {
  EnvSpec s;
  s.num_envs = 2;
  s.reward_terms = {"r"};
  s.episode_metrics = {"m"};
  return s;
}

// Three steps: env 0 ends episodes after steps 2 and 3, env 1 after step 3.
void record_three_steps(EpisodeStatistics& stats) {
  stats.begin_iteration();
  stats.record(batch(1, 2, false, false));
  stats.record(batch(3, 4, true, false, 0.5f));       // env 0: return 4, length 2
  stats.record(batch(5, 6, true, true, 0.0f, 1.0f));  // env 0: 5, 1; env 1: 12, 3
}

}  // namespace

TEST_CASE("episode statistics: window means, episode count and reward-term means",
          "[rl][episodes]") {
  EpisodeStatistics stats(spec(), 2);  // a window of the last two episodes
  record_three_steps(stats);
  const EpisodeSummary s = stats.summary(6);
  CHECK(s.episodes_finished == 3);
  // The window keeps (5, 1, m 0) and (12, 3, m 1); (4, 2, m 0.5) fell out.
  CHECK(s.mean_return == Approx(8.5));
  CHECK(s.mean_length == Approx(2.0));
  REQUIRE(s.episode_metrics.size() == 1);
  CHECK(s.episode_metrics[0] == Approx(0.5));
  REQUIRE(s.reward_terms.size() == 1);
  CHECK(s.reward_terms[0] == Approx(21.0 / 6.0));
  // A new iteration starts its sums and count afresh; the window and running episodes stay.
  stats.begin_iteration();
  const EpisodeSummary next = stats.summary(6);
  CHECK(next.episodes_finished == 0);
  CHECK(next.reward_terms[0] == 0.0);
  CHECK(next.mean_return == Approx(8.5));
}

TEST_CASE("episode statistics: an empty window reports zeros", "[rl][episodes]") {
  EpisodeStatistics stats(spec(), 10);
  stats.begin_iteration();
  stats.record(batch(1, 1, false, false));
  const EpisodeSummary s = stats.summary(2);
  CHECK(s.mean_return == 0.0);
  CHECK(s.episode_metrics == std::vector<double>{0.0});
}

TEST_CASE("episode statistics: saved and loaded, they continue exactly", "[rl][episodes]") {
  EpisodeStatistics a(spec(), 2), b(spec(), 2);
  a.begin_iteration();
  a.record(batch(1.25f, 2, false, false));
  a.record(batch(3, 4, true, false, 0.5f));
  a.record(batch(0.1f, 0.3f, false, false));  // env 0 runs its second episode, env 1 its first
  Checkpoint ck;
  a.save(ck);
  b.load(ck);
  for (EpisodeStatistics* s : {&a, &b}) {
    s->begin_iteration();
    s->record(batch(2, 2, true, true, 1.0f, 0.25f));
  }
  const EpisodeSummary sa = a.summary(2), sb = b.summary(2);
  CHECK(sa.mean_return == sb.mean_return);
  CHECK(sa.mean_length == sb.mean_length);
  CHECK(sa.episode_metrics == sb.episode_metrics);
  CHECK(sb.mean_return == Approx(((0.1 + 2.0) + (2 + 4 + 0.3 + 2)) / 2.0));
}
