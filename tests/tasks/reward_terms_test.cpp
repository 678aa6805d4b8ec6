// Every reward term of Table II against a value computed by hand.
#include "tasks/loco_manipulation/reward_terms.hpp"

#include <catch2/catch.hpp>

using namespace ogmp::tasks::rewards;

TEST_CASE("tracking terms", "[rewards]") {
  // |p - p_ref| = |(0.3, 0.4, 0)| = 0.5  ->  exp(-2.5)
  CHECK(base_position({1.3f, 0.4f, 0.5f}, {1.0f, 0.0f, 0.5f}) == Approx(std::exp(-2.5)));
  // yaw 0 vs yaw 90 degrees: <q, q_ref> = cos(45 deg), squared 0.5  ->  exp(-2.5)
  const float s = std::sqrt(0.5f);
  CHECK(base_orientation({1, 0, 0, 0}, {s, 0, 0, s}) == Approx(std::exp(-2.5)));
  // q and -q are the same rotation: no penalty
  CHECK(base_orientation({0, 0, 0, 1}, {0, 0, 0, -1}) == Approx(1.0));
  // |v - v_ref| = 1  ->  exp(-2)
  CHECK(base_linear_velocity({0.8f, 0.0f, 0.0f}, {0.8f, 1.0f, 0.0f}) == Approx(std::exp(-2.0)));
  // |w| = |(0, 0, 0.5)| -> exp(-1)
  CHECK(base_angular_velocity({0.0f, 0.0f, 0.5f}) == Approx(std::exp(-1.0)));
}

TEST_CASE("regularisation terms use the normalising constants", "[rewards]") {
  Eigen::ArrayXf tau(3), prev(3), qdot(3), q(3), q0(3);
  tau << 30, 40, 0;    // |tau| = 50
  prev << 30, 40, 10;  // |tau - prev| = 10
  qdot << 3, 4, 0;     // |qdot| = 5
  q << 0.1f, -0.2f, 0.3f;
  q0 << 0.0f, 0.0f, 0.5f;
  CHECK(torque_magnitude(tau, 100.0f) == Approx(std::exp(-5.0)));  // BH tau_max 100
  CHECK(torque_rate(tau, prev, 100.0f) == Approx(std::exp(-1.0)));
  CHECK(joint_velocity(qdot, 84.85f) == Approx(std::exp(-50.0 / 84.85)));  // BH qdot_max
  CHECK(default_joint_deviation(q, q0) == Approx(0.1 + 0.2 + 0.2));
}

TEST_CASE("object terms are gated by the mode", "[rewards]") {
  const Eigen::Vector3f base(0, 0, 0.5f), ball_near(0.3f, 0.0f, 0.07f), ball_far(0.6f, 0.0f, 0.07f);
  // |ball - base| = sqrt(0.09 + 0.1849) = 0.524 > 0.5 (the 3-D distance from the base)
  CHECK(object_proximity(ball_near, base, 0.5f, true) == 0.0f);
  CHECK(object_proximity(ball_near, base, 0.53f, true) == 1.0f);
  CHECK(object_proximity(ball_near, base, 0.53f, false) == 0.0f);
  CHECK(object_proximity(ball_far, base, 0.53f, true) == 0.0f);
  CHECK(object_position({2, 0, 0.07f}, {2, 0.5f, 0.07f}, true) == Approx(std::exp(-1.0)));
  CHECK(object_position({2, 0, 0.07f}, {2, 0.5f, 0.07f}, false) == 0.0f);
  CHECK(object_velocity({1.0f, 0, 0}, {1.5f, 0, 0}, true) == Approx(std::exp(-1.0)));
  CHECK(object_velocity({1.0f, 0, 0}, {1.5f, 0, 0}, false) == 0.0f);
  CHECK(object_at_rest({0.03f, 0.04f, 0.0f}, true) == 1.0f);  // |v| = 0.05: at rest
  CHECK(object_at_rest({0.03f, 0.05f, 0.0f}, true) == 0.0f);
  CHECK(object_at_rest({0.0f, 0.0f, 0.0f}, false) == 0.0f);
}

#include "tasks/loco_manipulation/episode_success.hpp"

TEST_CASE("success on synthetic final states", "[metrics]") {
  using ogmp::oracle::DetachVariant;
  using ogmp::tasks::episode_success;
  // The [success] values of assets/tasks/loco_manipulation.toml, detach threshold 0.4 m.
  const ogmp::tasks::SuccessCriteria c{0.4f, 1.0f, 0.5f, 0.1f};
  const Eigen::Vector2f target(3, 0), heading(1, 0);
  // Kick: robot at the target, ball 1.5 m past it along the heading.
  CHECK(
      episode_success(DetachVariant::kKick, c, {2.8f, 0.1f}, {4.5f, 0.3f}, 0.5f, target, heading));
  CHECK_FALSE(episode_success(DetachVariant::kKick, c, {2.8f, 0.1f}, {3.5f, 0.0f}, 0.5f, target,
                              heading));  // short
  CHECK_FALSE(episode_success(DetachVariant::kKick, c, {2.0f, 0.0f}, {4.5f, 0.0f}, 0.5f, target,
                              heading));  // robot away
  CHECK_FALSE(episode_success(DetachVariant::kKick, c, {2.8f, 0.1f}, {1.0f, 0.0f}, 0.5f, target,
                              heading));  // wrong way
  // Stop: the ball at rest near the target.
  CHECK(
      episode_success(DetachVariant::kStop, c, {3.1f, 0.0f}, {3.3f, 0.2f}, 0.05f, target, heading));
  CHECK_FALSE(episode_success(DetachVariant::kStop, c, {3.1f, 0.0f}, {3.3f, 0.2f}, 0.5f, target,
                              heading));  // rolling
  CHECK_FALSE(episode_success(DetachVariant::kStop, c, {3.1f, 0.0f}, {4.0f, 0.0f}, 0.0f, target,
                              heading));  // too far
  // Box: only where the box ends matters.
  CHECK(episode_success(DetachVariant::kBox, c, {0.0f, 0.0f}, {3.3f, 0.2f}, 0.0f, target, heading));
  CHECK_FALSE(
      episode_success(DetachVariant::kBox, c, {3.0f, 0.0f}, {2.5f, 0.0f}, 0.0f, target, heading));
}
