#include "oracle/reach_manipulate_detach.hpp"

#include <catch2/catch.hpp>

using namespace ogmp::oracle;
using Rmd = ReachManipulateDetachOracle;

namespace {

// A one-env scene moved by hand: robot, ball and target in the plane.
struct Scene {
  Eigen::MatrixXf robot = Eigen::MatrixXf::Zero(3, 1), object = Eigen::MatrixXf::Zero(3, 1);
  Eigen::MatrixXf target = Eigen::MatrixXf::Zero(2, 1);
  Eigen::ArrayXf yaw = Eigen::ArrayXf::Zero(1), heading = Eigen::ArrayXf::Zero(1);
  Scene() {
    robot(2, 0) = 0.5f;
    object(2, 0) = 0.07f;
    target(0, 0) = 3.0f;
  }
  RmdFeedback fb() const { return {robot, yaw, object, target, heading}; }
};

RmdParams soccer() {
  RmdParams p;
  p.variant = DetachVariant::kKick;
  p.reach_threshold = 0.4f;
  p.detach_threshold = 0.4f;
  p.speed = 0.8f;
  p.kick_speed = 1.5f;
  p.nominal_height = 0.5f;
  p.object_height = 0.07f;
  p.horizon_s = 1.0f;
  p.horizon_steps = 30;
  p.ranks[0] = 0;
  p.ranks[1] = 1;
  p.ranks[2] = 2;
  return p;
}

}  // namespace

TEST_CASE("guard regions follow the reach and detach distances", "[oracle][rmd]") {
  Rmd oracle(soccer(), 1);
  Scene s;
  ModeArray r;
  s.object(0, 0) = 1.0f;  // ball 1 m away, target 3 m away
  oracle.region(s.fb(), r);
  CHECK(r[0] == Rmd::kReach);
  s.object(0, 0) = 0.4f;  // ball at the reach threshold: manipulate
  oracle.region(s.fb(), r);
  CHECK(r[0] == Rmd::kManipulate);
  s.robot(0, 0) = 2.7f;  // robot within 0.4 m of the target, ball close: detach
  s.object(0, 0) = 3.0f;
  oracle.region(s.fb(), r);
  CHECK(r[0] == Rmd::kDetach);
  s.object(0, 0) = 5.0f;  // ball kicked away, robot at target: the region says reach
  oracle.region(s.fb(), r);
  CHECK(r[0] == Rmd::kReach);

  // Box: the detach distance is the object's, not the robot's.
  RmdParams box = soccer();
  box.variant = DetachVariant::kBox;
  box.reach_threshold = 0.757f;
  Rmd box_oracle(box, 1);
  Scene b;
  b.object(0, 0) = 2.8f;
  b.robot(0, 0) = 2.2f;
  box_oracle.region(b.fb(), r);
  CHECK(r[0] == Rmd::kDetach);
}

TEST_CASE("a scripted run through reach, manipulate, detach and back",
          "[oracle][rmd][preference]") {
  Rmd oracle(soccer(), 1);
  Scene s;
  s.object(0, 0) = 1.0f;
  oracle.begin(ModeArray::Ones(1).cast<uint8_t>(), s.fb());
  std::vector<int> modes;
  std::vector<float> penalties;
  Eigen::ArrayXf p;
  // (robot x, ball x) per step: approach, dribble to the target, kick, then the ball rolls
  // back within reach while the robot leaves the target (a fall back to manipulate).
  const std::vector<std::pair<float, float>> path = {
      {0.0f, 1.0f}, {0.4f, 1.0f}, {0.7f, 1.0f}, {1.5f, 1.8f}, {2.5f, 2.8f},
      {2.7f, 3.0f}, {2.7f, 4.5f}, {2.7f, 6.0f}, {2.0f, 2.2f}, {2.0f, 2.2f}};
  for (const auto& [robot_x, ball_x] : path) {
    oracle.advance_phase();
    s.robot(0, 0) = robot_x;
    s.object(0, 0) = ball_x;
    oracle.update(s.fb());
    modes.push_back(oracle.automaton().mode()[0]);
    oracle.automaton().preference(p);
    penalties.push_back(p[0]);
  }
  CHECK(modes == std::vector<int>{0, 0, 1, 1, 1, 2, 2, 2, 1, 1});
  CHECK(penalties == std::vector<float>{0, 0, 0, 0, 0, 0, 0, 0, -1, -1});
}

TEST_CASE("reach and manipulate references move at the reference speed", "[oracle][rmd]") {
  Rmd oracle(soccer(), 1);
  Scene s;
  s.object.col(0) << 0.6f, 0.8f, 0.07f;  // ball 1 m away at 53.13 degrees
  oracle.begin(Mask::Ones(1), s.fb());
  REQUIRE(oracle.automaton().mode()[0] == Rmd::kReach);
  const Eigen::VectorXf r15 = oracle.window().at(0, 15);  // half the 1 s horizon
  CHECK(r15[Rmd::kBasePos] == Approx(0.6f * 0.8f * 0.5f));
  CHECK(r15[Rmd::kBasePos + 1] == Approx(0.8f * 0.8f * 0.5f));
  CHECK(r15[Rmd::kBasePos + 2] == Approx(0.5f));
  CHECK(r15[Rmd::kBaseLinVel] == Approx(0.48f));
  CHECK(r15[Rmd::kBaseLinVel + 1] == Approx(0.64f));
  const float yaw = std::atan2(0.8f, 0.6f);
  CHECK(r15[Rmd::kBaseQuat] == Approx(std::cos(yaw / 2)));
  CHECK(r15[Rmd::kBaseQuat + 3] == Approx(std::sin(yaw / 2)));
  CHECK(r15.segment<3>(Rmd::kBaseAngVel).norm() == 0.0f);
  CHECK(oracle.window().at(0, 30)[Rmd::kBasePos] == Approx(0.6f * 0.8f).epsilon(1e-5));

  // Manipulate heads for the target instead.
  s.object.col(0) << 0.3f, 0.0f, 0.07f;
  oracle.advance_phase();
  oracle.update(s.fb());
  REQUIRE(oracle.automaton().mode()[0] == Rmd::kManipulate);
  CHECK(oracle.window().at(0, 0)[Rmd::kBaseQuat] == Approx(1.0f));  // facing +x, the target
  CHECK(oracle.window().at(0, 30)[Rmd::kBasePos] == Approx(0.8f));
  CHECK(oracle.automaton().phase()[0] == 0);
}

TEST_CASE("detach references: kick, stop and box", "[oracle][rmd]") {
  for (DetachVariant v : {DetachVariant::kKick, DetachVariant::kStop, DetachVariant::kBox}) {
    RmdParams p = soccer();
    p.variant = v;
    p.object_height = v == DetachVariant::kBox ? 0.25f : 0.07f;
    Rmd oracle(p, 1);
    Scene s;
    s.heading[0] = 0.5f;
    s.yaw[0] = -0.3f;
    s.target.col(0) << 2.0f, 1.0f;
    s.robot.col(0) << 1.9f, 1.05f, 0.5f;
    s.object.col(0) << 2.1f, 1.0f, v == DetachVariant::kBox ? 0.25f : 0.07f;
    oracle.begin(Mask::Ones(1), s.fb());
    REQUIRE(oracle.automaton().mode()[0] == Rmd::kDetach);
    const Eigen::VectorXf r = oracle.window().at(0, 10);
    const float t = 10.0f / 30.0f;
    if (v == DetachVariant::kKick) {
      CHECK(r[Rmd::kBasePos] == Approx(2.0f));  // base holds the target
      CHECK(r[Rmd::kObjectPos] == Approx(2.1f + 1.5f * t * std::cos(0.5f)));
      CHECK(r[Rmd::kObjectPos + 1] == Approx(1.0f + 1.5f * t * std::sin(0.5f)));
      CHECK(r[Rmd::kObjectVel] == Approx(1.5f * std::cos(0.5f)));
      CHECK(r[Rmd::kBaseQuat + 3] == Approx(std::sin(0.25f)));  // facing the heading
    } else if (v == DetachVariant::kStop) {
      CHECK(r[Rmd::kBasePos] == Approx(2.0f));
      CHECK(r[Rmd::kObjectPos] == Approx(2.1f));  // the ball is held where it is, at rest
      CHECK(r.segment<3>(Rmd::kObjectVel).norm() == 0.0f);
    } else {
      CHECK(r[Rmd::kBasePos] == Approx(1.9f));    // the base holds its place
      CHECK(r[Rmd::kObjectPos] == Approx(2.0f));  // the box sits on the target
      CHECK(r[Rmd::kObjectPos + 2] == Approx(0.25f));
      CHECK(r[Rmd::kBaseQuat + 3] == Approx(std::sin(-0.15f)));  // yaw left free: the robot's own
    }
    CHECK(r.segment<3>(Rmd::kBaseLinVel).norm() == 0.0f);
  }
}
