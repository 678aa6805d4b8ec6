#include "oracle/reach_avoid_oracle.hpp"

#include <catch2/catch.hpp>

using namespace ogmp::oracle;

namespace {

struct Scene {
  Eigen::MatrixXf robot, obstacle, goal;
  explicit Scene(int n)
      : robot(Eigen::MatrixXf::Zero(2, n)),
        obstacle(Eigen::MatrixXf::Zero(2, n)),
        goal(Eigen::MatrixXf::Zero(2, n)) {}
  ReachAvoidFeedback fb() const { return {robot, obstacle, goal}; }
};

ReachAvoidParams params() {
  ReachAvoidParams p;
  p.speed = 1.0f;
  p.avoid_distance = 1.0f;
  p.goal_slow_radius = 0.5f;
  p.avoid_outward = 0.0f;
  p.horizon_s = 1.0f;
  p.horizon_steps = 10;
  p.reach_rank = 1;
  p.avoid_rank = 0;
  return p;
}

}  // namespace

TEST_CASE("reach-avoid guard: avoid within delta of the obstacle", "[oracle][reach_avoid]") {
  ReachAvoidOracle oracle(params(), 3);
  Scene s(3);
  s.obstacle.col(0) << 0.99f, 0.0f;  // inside delta
  s.obstacle.col(1) << 1.0f, 0.0f;   // exactly delta: reach
  s.obstacle.col(2) << 3.0f, 0.0f;
  ModeArray region;
  oracle.region(s.fb(), region);
  CHECK(region[0] == ReachAvoidOracle::kAvoid);
  CHECK(region[1] == ReachAvoidOracle::kReach);
  CHECK(region[2] == ReachAvoidOracle::kReach);
}

TEST_CASE("reach reference: straight to the goal at the reference speed", "[oracle][reach_avoid]") {
  ReachAvoidOracle oracle(params(), 1);
  Scene s(1);
  s.goal.col(0) << 5.0f, 0.0f;
  s.obstacle.col(0) << 0.0f, 10.0f;
  oracle.begin(Mask::Ones(1), s.fb());
  CHECK(oracle.automaton().mode()[0] == ReachAvoidOracle::kReach);
  for (int k = 0; k <= 10; ++k) {
    const Eigen::Vector4f r = oracle.window().at(0, k);
    CHECK(r[0] == Approx(0.1f * k).margin(1e-5));  // 1 m/s over 0.1 s samples
    CHECK(r[1] == Approx(0.0f).margin(1e-6));
    CHECK(r[2] == Approx(1.0f));
  }
}

TEST_CASE("reach reference slows to rest at the goal", "[oracle][reach_avoid]") {
  ReachAvoidOracle oracle(params(), 1);
  Scene s(1);
  s.goal.col(0) << 0.25f, 0.0f;  // inside the 0.5 m slow radius: speed = 0.5 m/s
  s.obstacle.col(0) << 0.0f, 10.0f;
  oracle.begin(Mask::Ones(1), s.fb());
  CHECK(oracle.window().at(0, 0)[2] == Approx(0.5f));
  // Exponential approach: every sample 20% closer (h * speed / radius = 0.2).
  CHECK(oracle.window().at(0, 1)[0] == Approx(0.25f * 0.2f));
  CHECK(oracle.window().at(0, 10)[0] == Approx(0.25f * (1 - std::pow(0.8f, 10))).epsilon(1e-4));
}

TEST_CASE("avoid reference goes around the obstacle on the free side", "[oracle][reach_avoid]") {
  ReachAvoidOracle oracle(params(), 1);
  Scene s(1);
  s.goal.col(0) << 5.0f, 0.0f;
  s.obstacle.col(0) << 0.5f, 0.1f;  // slightly left of the line to the goal: pass on the right
  oracle.begin(Mask::Ones(1), s.fb());
  REQUIRE(oracle.automaton().mode()[0] == ReachAvoidOracle::kAvoid);
  const Eigen::Vector4f r0 = oracle.window().at(0, 0);
  // The velocity is perpendicular to the obstacle direction (no outward tilt here) and to the
  // right.
  const Eigen::Vector2f to_obstacle(0.5f, 0.1f);
  CHECK(r0.tail<2>().dot(to_obstacle.normalized()) == Approx(0.0f).margin(1e-5));
  CHECK(r0[3] < 0.0f);
  CHECK(r0.tail<2>().norm() == Approx(1.0f));
  // The window never gets closer to the obstacle than where it started.
  for (int k = 0; k <= 10; ++k) {
    CHECK((oracle.window().at(0, k).head<2>() - s.obstacle.col(0)).norm() >=
          to_obstacle.norm() - 1e-4f);
  }
}

TEST_CASE("update replans on a mode switch and the preference sees ranks",
          "[oracle][reach_avoid]") {
  ReachAvoidOracle oracle(params(), 1);  // reach rank 1, avoid rank 0
  Scene s(1);
  s.goal.col(0) << 5.0f, 0.0f;
  s.obstacle.col(0) << 3.0f, 0.0f;
  oracle.begin(Mask::Ones(1), s.fb());
  oracle.advance_phase();
  s.robot.col(0) << 2.5f, 0.0f;  // now within delta
  oracle.update(s.fb());
  CHECK(oracle.automaton().switched()[0] == 1);
  CHECK(oracle.automaton().mode()[0] == ReachAvoidOracle::kAvoid);
  CHECK(oracle.automaton().phase()[0] == 0);
  CHECK(oracle.window().at(0, 0)[0] == Approx(2.5f));  // replanned from the current position
  Eigen::ArrayXf p;
  oracle.automaton().preference(p);
  CHECK(p[0] == -1.0f);
}
