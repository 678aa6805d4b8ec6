// The task tables (tasks/term_table.hpp): names, sizes and kinds, that the env spec follows from
// them, that the weights are read from the config under their keys, and the table expansions on
// a hand-made table.
#include "tasks/term_table.hpp"

#include <catch2/catch.hpp>
#include <set>

#include "common/error.hpp"
#include "tasks/reach_avoid/reach_avoid_env.hpp"
#include "tasks/task_factory.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
namespace ra = tasks::reach_avoid;

namespace {

struct Toy {
  float x;
  bool flag;
};

constexpr std::array<tasks::RewardTerm<Toy>, 3> kToyTerms{{
    {"double", "reward.double", [](const Toy& in) { return 2.0f * in.x; }},
    {"flag", "reward.flag", [](const Toy& in) { return in.flag ? 1.0f : 0.0f; }, true},
    {"square", "reward.square", [](const Toy& in) { return in.x * in.x; }, false, 0.0},
}};

constexpr std::array<tasks::ObservationSegment<Toy>, 3> kToySegments{{
    {"x", tasks::entries(1), [](const Toy& in, int, tasks::ObservationSlice o) { o[0] = in.x; }},
    {"per_joint", tasks::per_joint(2),
     [](const Toy& in, int e, tasks::ObservationSlice o) { o.setConstant(in.x + e); }},
    {"flag", tasks::entries(1),
     [](const Toy& in, int, tasks::ObservationSlice o) { o[0] = in.flag ? 1.0f : -1.0f; }},
}};

template <typename Table>
bool names_unique(const Table& t) {
  std::set<std::string_view> seen;
  for (const auto& row : t) {
    if (!seen.insert(row.name).second) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("term tables: reward terms are weighted in table order", "[tasks][tables]") {
  const std::array<float, 3> w{0.5f, -2.0f, 3.0f};
  Eigen::VectorXf t(3);
  tasks::write_reward_terms<kToyTerms>(w, Toy{1.5f, true}, t);
  CHECK(t[0] == 0.5f * 3.0f);
  CHECK(t[1] == -2.0f);
  CHECK(t[2] == 3.0f * 2.25f);
  CHECK(tasks::term_index(kToyTerms, "square") == 2);
  CHECK(tasks::term_index(kToyTerms, "cube") == -1);
}

TEST_CASE("term tables: weights come from the config under their keys", "[tasks][tables][config]") {
  const Config c =
      Config::from_string("[reward]\ndouble = 0.25\nflag = 4.0\nsquare = 1\n", "toy.toml");
  const auto w = tasks::read_weights(c, kToyTerms);
  CHECK(w[0] == 0.25f);
  CHECK(w[1] == 4.0f);
  CHECK(w[2] == 1.0f);
  // A regularisation term is multiplied by 0 where the robot is not regularised.
  const auto off = tasks::read_weights(c, kToyTerms, false);
  CHECK(off[0] == 0.25f);
  CHECK(off[1] == 0.0f);
  // A weight below the row's minimum is named with its key and file.
  const Config bad =
      Config::from_string("[reward]\ndouble = 0.25\nflag = 4.0\nsquare = -1\n", "bad.toml");
  CHECK_THROWS_WITH(tasks::read_weights(bad, kToyTerms),
                    Contains("reward.square") && Contains("bad.toml") && Contains("at least 0"));
  const Config missing = Config::from_string("[reward]\ndouble = 0.25\n", "short.toml");
  CHECK_THROWS_WITH(tasks::read_weights(missing, kToyTerms), Contains("reward.flag"));
}

TEST_CASE("term tables: the observation layout follows the segment sizes", "[tasks][tables]") {
  const auto layout = tasks::observation_layout(kToySegments, 3);  // 3 joints: per_joint(2) is 6
  REQUIRE(layout.size() == 3);
  CHECK(layout[0].name == "x");
  CHECK(layout[1].offset == 1);
  CHECK(layout[1].size == 6);
  CHECK(layout[2].offset == 7);
  CHECK(tasks::observation_size(layout) == 8);
  static_assert(tasks::observation_size(kToySegments, 3) == 8);
  Eigen::MatrixXf obs = Eigen::MatrixXf::Zero(8, 2);
  tasks::write_observation<kToySegments>(Toy{0.5f, false}, 1, layout, obs.col(1));
  Eigen::VectorXf expected(8);
  expected << 0.5f, 1.5f, 1.5f, 1.5f, 1.5f, 1.5f, 1.5f, -1.0f;
  CHECK(obs.col(1) == expected);
  CHECK(obs.col(0).isZero());
}

TEST_CASE("reach-avoid tables: names, sizes and kinds", "[tasks][tables][reach_avoid]") {
  CHECK(tasks::term_names(ra::kRewardTerms) ==
        std::vector<std::string>{"tracking_position", "tracking_velocity", "preference",
                                 "termination"});
  CHECK(tasks::term_names(ra::kEpisodeMetrics) ==
        std::vector<std::string>{"success", "collision", "goal_reached", "rho_terminated"});
  const auto layout = tasks::observation_layout(ra::kObservationSegments, 0);
  CHECK(tasks::term_names(ra::kObservationSegments) ==
        std::vector<std::string>{"position", "velocity", "obstacle_relative", "goal_relative",
                                 "phase"});
  for (size_t k = 0; k < layout.size(); ++k) {
    CHECK(layout[k].offset == static_cast<int>(2 * k));  // five segments of 2
    CHECK(layout[k].size == 2);
  }
  CHECK(tasks::ReachAvoidEnv::kObsDim == 10);
  CHECK(names_unique(ra::kRewardTerms));
  CHECK(names_unique(ra::kEpisodeMetrics));
  const auto kinds = tasks::metric_kinds(ra::kEpisodeMetrics);
  CHECK(std::count(kinds.begin(), kinds.end(), rl::MetricKind::kSuccess) == 1);
  CHECK(std::count(kinds.begin(), kinds.end(), rl::MetricKind::kCount) == 0);
  // Every weight key is a key of the task's defaults.
  const Config c = tasks::load_task_config("reach-avoid");
  for (const auto& t : ra::kRewardTerms) CHECK(c.has(t.weight_key));
}

TEST_CASE("reach-avoid: the spec and the batch follow from the tables",
          "[tasks][tables][reach_avoid]") {
  tasks::ReachAvoidSettings s =
      tasks::ReachAvoidSettings::from_config(tasks::load_task_config("reach-avoid"));
  s.num_envs = 3;
  tasks::ReachAvoidEnv env(s);
  const rl::EnvSpec& spec = env.spec();
  CHECK(spec.reward_terms == tasks::term_names(ra::kRewardTerms));
  CHECK(spec.episode_metrics == tasks::term_names(ra::kEpisodeMetrics));
  CHECK(spec.episode_metric_kinds == tasks::metric_kinds(ra::kEpisodeMetrics));
  CHECK(spec.success_metric() == tasks::term_index(ra::kEpisodeMetrics, "success"));
  CHECK(spec.metric_kind(1) == rl::MetricKind::kRate);
  REQUIRE(spec.observation_segments.size() == ra::kObservationSegments.size());
  CHECK(spec.obs_dim == 10);
  env.reset(1);
  CHECK(env.batch().obs.rows() == spec.obs_dim);
  CHECK(env.batch().reward_terms.rows() == static_cast<Eigen::Index>(spec.reward_terms.size()));
  CHECK(env.batch().episode_metrics.rows() ==
        static_cast<Eigen::Index>(spec.episode_metrics.size()));
  // The weights are the config's, in table order.
  CHECK(s.weights[static_cast<size_t>(tasks::term_index(ra::kRewardTerms, "preference"))] == 5.0f);
}
