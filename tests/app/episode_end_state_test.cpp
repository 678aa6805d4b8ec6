// Where episodes ended: distances and heights from end traces built by hand, grouped by the end
// cause with the time-limit episodes split by success; and on a real task's traces.
#include "app/episode_end_state.hpp"

#include <catch2/catch.hpp>

#include "app/eval_report.hpp"
#include "app/run_config.hpp"
#include "tests/support/zero_policy.hpp"

using namespace ogmp;

namespace {

// Trace rows in an order other than the task's, to show that the names, not positions, count.
const std::vector<std::string> kTraceNames = {"target_x", "target_y", "robot_x",  "robot_y",
                                              "base_z",   "object_x", "object_y", "mode"};

// An episode that ended with the robot at (rx, ry), base height z and the object at (ox, oy),
// the target at (3, 1); cause: an index into {"fall", "time limit"}.
rl::EpisodeRecord episode(float rx, float ry, float z, float ox, float oy, int cause,
                          bool success) {
  rl::EpisodeRecord e;
  e.end_trace = {3.0f, 1.0f, rx, ry, z, ox, oy, 2.0f};
  e.end_cause = cause;
  e.metrics = {success ? 1.0 : 0.0};
  return e;
}

rl::EvalResult result(std::vector<rl::EpisodeRecord> episodes) {
  rl::EvalResult r;
  r.metric_names = {"success"};
  r.metric_kinds = {rl::MetricKind::kSuccess};
  r.end_causes = {"fall", "time limit"};
  r.trace_names = kTraceNames;
  r.episodes = std::move(episodes);
  return r;
}

}  // namespace

TEST_CASE("an episode's end state is read off its end trace by name", "[app][eval]") {
  const rl::EvalResult r = result({
      episode(3.0f, 1.0f, 0.50f, 3.3f, 1.4f, 1, true),    // at the target, ball 0.5 m off
      episode(0.0f, -3.0f, 0.25f, 3.0f, 1.0f, 0, false),  // robot 5 m off, ball on the target
  });
  const std::vector<app::EpisodeEndState> s = app::episode_end_states(r);
  REQUIRE(s.size() == 2);
  CHECK(s[0].robot_to_target == Approx(0.0).margin(1e-6));
  CHECK(s[0].object_to_target == Approx(0.5).epsilon(1e-5));
  CHECK(s[0].base_z == Approx(0.5));
  CHECK(s[1].robot_to_target == Approx(5.0).epsilon(1e-6));
  CHECK(s[1].object_to_target == Approx(0.0).margin(1e-6));
  CHECK(s[1].base_z == Approx(0.25));
}

TEST_CASE("end states are grouped by cause, the time limit split by success", "[app][eval]") {
  const rl::EvalResult r = result({
      episode(3.0f, 1.0f, 0.50f, 3.0f, 1.6f, 1, true),   // time limit, succeeded: ball 0.6
      episode(3.0f, 1.2f, 0.40f, 4.0f, 1.0f, 1, false),  // time limit, failed: robot 0.2, ball 1
      episode(3.0f, 1.4f, 0.44f, 5.0f, 1.0f, 1, false),  // robot 0.4, ball 2
      episode(3.0f, 1.6f, 0.42f, 6.0f, 1.0f, 1, false),  // robot 0.6, ball 3
      episode(3.0f, 0.0f, 0.20f, 3.0f, 1.0f, 0, false),  // fall: robot 1, ball 0
  });
  const std::vector<app::EndStateGroup> g = app::end_state_groups(r, app::episode_end_states(r));
  REQUIRE(g.size() == 3);
  CHECK(g[0].label == "fall");
  CHECK(g[0].episodes == 1);
  CHECK(g[0].median.robot_to_target == Approx(1.0));
  CHECK(g[1].label == "time limit, succeeded");
  CHECK(g[1].episodes == 1);
  CHECK(g[1].median.object_to_target == Approx(0.6).epsilon(1e-5));
  CHECK(g[2].label == "time limit, not succeeded");
  CHECK(g[2].episodes == 3);
  CHECK(g[2].median.robot_to_target == Approx(0.4).epsilon(1e-5));
  CHECK(g[2].median.object_to_target == Approx(2.0).epsilon(1e-5));
  CHECK(g[2].median.base_z == Approx(0.42).epsilon(1e-5));

  const nlohmann::json j = app::end_state_groups_json(g);
  CHECK(j.size() == 3);
  CHECK(j["time limit, not succeeded"]["episodes"] == 3);
  CHECK(j["time limit, not succeeded"]["median_object_to_target_m"].get<double>() ==
        Approx(2.0).epsilon(1e-5));
}

TEST_CASE("no end states without a target in the trace or without end traces", "[app][eval]") {
  rl::EvalResult r = result({episode(0, 0, 0.5f, 1, 0, 1, false)});
  r.trace_names = {"robot_x", "robot_y", "obstacle_x", "obstacle_y"};  // reach-avoid's kind
  CHECK(app::episode_end_states(r).empty());
  CHECK(app::end_state_groups(r, app::episode_end_states(r)).empty());
  rl::EvalResult no_trace = result({rl::EpisodeRecord{}});
  CHECK(app::episode_end_states(no_trace).empty());
}

TEST_CASE("a robot that holds its pose ends where it stood, the ball untouched",
          "[app][eval][integration]") {
  app::EvalRequest req;
  req.episodes = 4;
  req.seed = 5;
  test::ZeroPolicy policy(12);
  // Berkeley Humanoid soccer-kick: the ball starts 1 m ahead and the target 3 m ahead
  // (docs/reference-settings.md). Zero actions hold the default pose: the robot stands, or with
  // the evaluation's joint offsets topples within its own height (0.5 m) of the start.
  const rl::EvalResult r =
      app::run_evaluation(app::task_config("soccer-kick", "berkeley_humanoid", {}), policy, req);
  const std::vector<app::EpisodeEndState> s = app::episode_end_states(r);
  REQUIRE(s.size() == 4);
  int falls = 0;
  for (size_t e = 0; e < s.size(); ++e) {
    const std::string& cause = r.end_causes[static_cast<size_t>(r.episodes[e].end_cause)];
    CHECK(s[e].object_to_target == Approx(2.0).margin(0.05));
    if (cause == "fall") {
      ++falls;
      CHECK(s[e].base_z < 0.3);  // the task's fall height for this robot
      CHECK(s[e].robot_to_target > 2.4);
      CHECK(s[e].robot_to_target < 3.6);
    } else {
      CHECK(cause == "time limit");
      CHECK(s[e].base_z > 0.45);
      CHECK(s[e].robot_to_target == Approx(3.0).margin(0.1));
    }
  }
  int grouped = 0;
  for (const app::EndStateGroup& g : app::end_state_groups(r, s)) {
    CHECK((g.label == "fall" || g.label == "time limit, not succeeded"));
    if (g.label == "fall") CHECK(g.episodes == falls);
    grouped += g.episodes;
  }
  CHECK(grouped == 4);
  const nlohmann::json j = app::eval_json(r, "soccer-kick", req.seed);
  REQUIRE(j.contains("end_state_by_cause"));
  CHECK(j["per_episode"][0]["end_object_to_target_m"].get<double>() == Approx(2.0).margin(0.05));
}
