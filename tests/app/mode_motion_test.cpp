// The speeds of the base and the object in each oracle mode: the means worked out by hand, the
// JSON's shape, and an evaluation of a robot that stands still at its default pose.
#include "app/mode_motion.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "app/eval_report.hpp"
#include "app/run_config.hpp"
#include "tests/support/zero_policy.hpp"

using namespace ogmp;

namespace {

app::ModeMotion three_modes() {
  return app::ModeMotion({"reach", "manipulate", "detach"}, 0.8);
}

}  // namespace

TEST_CASE("mode motion averages each mode's steps on its own", "[app][mode_motion]") {
  app::ModeMotion m = three_modes();
  m.add(0, 0.5, 0.0, 0.5);
  m.add(0, 0.7, 0.1, -0.1);
  m.add(1, 0.4, 0.2, 0.3);
  CHECK(m.steps == std::vector<long long>{2, 1, 0});
  CHECK(m.base_speed(0) == Approx(0.6));
  CHECK(m.object_speed(0) == Approx(0.05));
  CHECK(m.approach_speed(0) == Approx(0.2));
  CHECK(m.base_speed(1) == Approx(0.4));
  CHECK(m.approach_speed(1) == Approx(0.3));
  CHECK(m.object_speed(1) == Approx(0.2));
  CHECK(m.base_speed(2) == 0.0);  // never entered: no division by zero

  const nlohmann::json j = app::mode_motion_json(m);
  CHECK(j["mode_motion"]["reference_speed_m_per_s"].get<double>() == Approx(0.8));
  const nlohmann::json& reach = j["mode_motion"]["modes"]["reach"];
  CHECK(reach["steps"] == 2);
  CHECK(reach["base_speed_m_per_s"].get<double>() == Approx(0.6));
  CHECK(reach["object_speed_m_per_s"].get<double>() == Approx(0.05));
  CHECK(reach["base_approach_speed_m_per_s"].get<double>() == Approx(0.2));
  CHECK(j["mode_motion"]["modes"]["detach"]["steps"] == 0);
  // A task without modes reports nothing.
  CHECK(app::mode_motion_json(app::ModeMotion{}).empty());
}

TEST_CASE("a step counts the horizontal speeds of the envs still in their first episode",
          "[app][mode_motion]") {
  engine::PoolState st;
  st.resize(4, 1, 2);
  st.base_pos.setZero();
  st.base_lin_vel.setZero();
  st.object_pos.setZero();
  st.object_lin_vel.setZero();
  // Env 0 reaches for an object 1 m along +x (3 m/s of its 5 towards it); env 3 manipulates
  // towards a target 2 m along -y, straight at it. Their targets: env 0's behind it, not its goal.
  st.object_pos.row(0) << 1.0f, 0.0f, 0.07f;
  Eigen::MatrixXf target = Eigen::MatrixXf::Zero(2, 4);
  target.col(0) << -5.0f, 0.0f;
  target.col(3) << 0.0f, -2.0f;
  st.base_pos.row(3) << 0.0f, 0.0f, 0.5f;
  st.base_lin_vel.row(0) << 3.0f, 4.0f, 12.0f;  // 5 m/s across the ground, whatever its z
  st.object_lin_vel.row(0) << 0.6f, -0.8f, -9.0f;
  st.base_lin_vel.row(1) << 1.0f, 0.0f, 0.0f;   // its episode ended in this step
  st.base_lin_vel.row(2) << 0.0f, 2.0f, 0.0f;   // past its first episode
  st.base_lin_vel.row(3) << 0.0f, -0.5f, 0.0f;  // in manipulate
  rl::StepBatch b;
  b.mode_from = Eigen::ArrayXi::Zero(4);
  b.mode_from(3) = 1;
  b.terminated = rl::Mask::Zero(4);
  b.truncated = rl::Mask::Zero(4);
  b.truncated(1) = 1;
  rl::Mask counted = rl::Mask::Ones(4);
  counted(2) = 0;
  app::ModeMotion m = three_modes();
  m.add_step(st, target, b, counted);
  CHECK(m.steps == std::vector<long long>{1, 1, 0});
  CHECK(m.base_speed(0) == Approx(5.0));
  CHECK(m.approach_speed(0) == Approx(3.0));
  CHECK(m.object_speed(0) == Approx(1.0));
  CHECK(m.base_speed(1) == Approx(0.5));
  CHECK(m.approach_speed(1) == Approx(0.5));
  CHECK(m.object_speed(1) == 0.0);
}

TEST_CASE("a robot standing at its default pose moves neither itself nor the ball",
          "[app][mode_motion][integration]") {
  // Without the evaluation's random joint offsets at the start (env.eval_joint_offset), which can
  // topple a robot that only holds its pose.
  const Config config =
      app::task_config("soccer-kick", "berkeley_humanoid", {"env.eval_joint_offset=0"});
  app::EvalRequest req;
  req.episodes = 3;
  req.seed = 5;
  test::ZeroPolicy policy(12);  // holds the default pose
  app::ActuatorStats limits;
  app::ModeMotion motion;
  const rl::EvalResult r = app::run_evaluation(config, policy, req, {}, nullptr, &limits, &motion);
  for (const rl::EpisodeRecord& e : r.episodes) CHECK(e.length == 450);  // 15 s at 30 Hz
  REQUIRE(motion.modes == std::vector<std::string>{"reach", "manipulate", "detach"});
  // Berkeley Humanoid's soccer speed (docs/reference-settings.md, "Speeds").
  CHECK(motion.reference_speed == Approx(0.8));
  // The ball starts 1 m away and nothing walks to it: every step is in reach, each episode's last
  // one left out (the env has reset by then), as the actuator statistics count them.
  CHECK(motion.steps[0] == 3 * 449);
  CHECK(motion.steps[0] == limits.steps);
  CHECK(motion.steps[1] == 0);
  CHECK(motion.steps[2] == 0);
  CHECK(motion.base_speed(0) < 0.05);
  CHECK(std::abs(motion.approach_speed(0)) <= motion.base_speed(0));
  CHECK(motion.object_speed(0) < 1e-3);

  // Reach-avoid has no robot or object: it adds nothing.
  app::ModeMotion none;
  test::ZeroPolicy still(2);
  app::run_evaluation(app::task_config("reach-avoid", "", {}), still, req, {}, nullptr, nullptr,
                      &none);
  CHECK(none.modes.empty());
}
