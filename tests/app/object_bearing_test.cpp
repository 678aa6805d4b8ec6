// Bearings of the object at the start and the outcome bins, on episodes built by hand: the
// expected angles follow from the positions and headings written here.
#include "app/object_bearing.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "app/eval_report.hpp"
#include "app/run_config.hpp"
#include "tests/support/zero_policy.hpp"

using namespace ogmp;

namespace {

const std::vector<std::string> kTraceNames = {"robot_x",  "robot_y",  "base_z",
                                              "object_x", "object_y", "base_qw",
                                              "base_qx",  "base_qy",  "base_qz"};

// An episode whose robot stands at (rx, ry) with heading `yaw` (radians) and whose object is at
// (ox, oy); metrics {success, fall}.
rl::EpisodeRecord episode(double rx, double ry, double yaw, double ox, double oy, bool success,
                          bool fall) {
  rl::EpisodeRecord e;
  const float w = static_cast<float>(std::cos(yaw / 2)), z = static_cast<float>(std::sin(yaw / 2));
  e.start_trace = {float(rx), float(ry), 0.5f, float(ox), float(oy), w, 0.0f, 0.0f, z};
  e.metrics = {success ? 1.0 : 0.0, fall ? 1.0 : 0.0};
  e.length = 10;
  return e;
}

rl::EvalResult result(std::vector<rl::EpisodeRecord> episodes) {
  rl::EvalResult r;
  r.metric_names = {"success", "fall"};
  r.metric_kinds = {rl::MetricKind::kSuccess, rl::MetricKind::kRate};
  r.trace_names = kTraceNames;
  r.episodes = std::move(episodes);
  return r;
}

}  // namespace

TEST_CASE("the object's starting bearing is measured from the robot's heading", "[app][eval]") {
  const double quarter = M_PI / 2;
  const rl::EvalResult r = result({
      episode(0, 0, 0, 1, 0, true, false),              // ahead: 0
      episode(0, 0, 0, -1, 0, false, true),             // behind: 180
      episode(0, 0, 0, 0, 1, true, false),              // left: 90
      episode(0, 0, 0, 0, -1, true, false),             // right: 90 as well
      episode(0, 0, quarter, 0, 1, true, false),        // facing +y, object at +y: 0
      episode(1, 1, quarter, 1, 0, false, true),        // facing +y, object at -y from it: 180
      episode(0, 0, 3 * quarter, 1, 1, true, false),    // facing -y, object at 45 deg: 135
      episode(0, 0, -0.9 * M_PI, -1, 0.2, true, false)  // across the +-180 seam
  });
  const std::vector<double> b = app::object_start_bearings(r);
  REQUIRE(b.size() == 8);
  CHECK(b[0] == Approx(0).margin(1e-4));
  CHECK(b[1] == Approx(180).margin(1e-4));
  CHECK(b[2] == Approx(90).margin(1e-4));
  CHECK(b[3] == Approx(90).margin(1e-4));
  CHECK(b[4] == Approx(0).margin(1e-3));
  CHECK(b[5] == Approx(180).margin(1e-3));
  CHECK(b[6] == Approx(135).margin(1e-3));
  // Heading -162 deg, object's direction atan2(0.2, -1) = 168.69 deg: 29.31 deg apart.
  CHECK(b[7] == Approx(360 - 162 - 168.690067525979787).margin(1e-3));

  const std::vector<app::BearingBin> bins = app::bearing_bins(r, b, 60.0);
  REQUIRE(bins.size() == 3);
  // [0, 60): 0, 0, 29.3 (three, all succeed); [60, 120): 90, 90; [120, 180]: 180, 180, 135.
  CHECK(bins[0].episodes == 3);
  CHECK(bins[0].success == Approx(1.0));
  CHECK(bins[0].fall == Approx(0.0));
  CHECK(bins[1].episodes == 2);
  CHECK(bins[1].from == 60.0);
  CHECK(bins[1].to == 120.0);
  CHECK(bins[2].episodes == 3);
  CHECK(bins[2].to == 180.0);
  CHECK(bins[2].success == Approx(1.0 / 3));
  CHECK(bins[2].fall == Approx(2.0 / 3));

  const nlohmann::json j = app::bearing_bins_json(bins);
  REQUIRE(j.size() == 3);
  CHECK(j[2]["episodes"] == 3);
  CHECK(j[2]["fall_rate"].get<double>() == Approx(2.0 / 3));
}

TEST_CASE("no bearings without an object in the trace or without start traces", "[app][eval]") {
  rl::EvalResult r = result({episode(0, 0, 0, 1, 0, true, false)});
  r.trace_names = {"robot_x", "robot_y", "obstacle_x", "obstacle_y"};  // reach-avoid's kind
  CHECK(app::object_start_bearings(r).empty());
  CHECK(app::bearing_bins(r, app::object_start_bearings(r)).empty());

  rl::EvalResult no_trace = result({rl::EpisodeRecord{}});
  CHECK(app::object_start_bearings(no_trace).empty());
}

TEST_CASE("the loco-manipulation tasks' traces give the box's and the ball's bearings",
          "[app][eval][integration]") {
  app::EvalRequest req;
  req.episodes = 12;
  req.seed = 3;
  test::ZeroPolicy policy(12);
  // move-box: the box starts 1 m away at a uniform heading (docs/reference-settings.md), so its
  // bearings spread over the half-turn.
  const rl::EvalResult box =
      app::run_evaluation(app::task_config("move-box", "berkeley_humanoid", {}), policy, req);
  const std::vector<double> b = app::object_start_bearings(box);
  REQUIRE(b.size() == 12);
  for (double v : b) {
    CHECK(v >= 0.0);
    CHECK(v <= 180.0);
  }
  const std::vector<app::BearingBin> bins = app::bearing_bins(box, b);
  CHECK(std::count_if(bins.begin(), bins.end(),
                      [](const app::BearingBin& x) { return x.episodes > 0; }) >= 3);
  // soccer-kick: the ball starts straight ahead.
  const rl::EvalResult ball =
      app::run_evaluation(app::task_config("soccer-kick", "berkeley_humanoid", {}), policy, req);
  const std::vector<double> k = app::object_start_bearings(ball);
  REQUIRE(k.size() == 12);
  for (double v : k) CHECK(v < 5.0);
}
