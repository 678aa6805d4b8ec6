// The PD actuator: the torque law (gains, effort clip, DC-motor torque-speed box, friction) and
// a step response in simulation that settles.
#include "engine/pd_actuator.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/world_pool.hpp"
#include "test_paths.hpp"
#include "tests/support/task_scene.hpp"

using namespace ogmp::engine;

TEST_CASE("pd_torque is Kp (q* - q) - Kd qdot, clipped to the effort limit", "[pd]") {
  JointActuator a;
  a.kp = 10;
  a.kd = 2;
  a.effort = 5;
  CHECK(pd_torque(a, 0.3, 0.1, 0.5) == Approx(10 * 0.2 - 2 * 0.5));
  CHECK(pd_torque(a, 2.0, 0.0, 0.0) == Approx(5.0));
  CHECK(pd_torque(a, -2.0, 0.0, 0.0) == Approx(-5.0));
}

TEST_CASE("the DC-motor torque-speed line narrows the clip", "[pd]") {
  JointActuator a;
  a.kp = 1000;
  a.effort = 30;
  a.saturation = 60;
  a.velocity_limit = 20;
  // At qdot = 15: tau_hi = 60 (1 - 15/20) = 15 < 30; tau_lo = clamp(60 (-1 - 0.75), -30, 0) = -30.
  CHECK(pd_torque(a, 10, 0, 15) == Approx(15.0));
  CHECK(pd_torque(a, -10, 0, 15) == Approx(-30.0));
  // Beyond the no-load speed no positive torque is available.
  CHECK(pd_torque(a, 10, 0, 25) == Approx(0.0));
}

TEST_CASE("pd_torque says when the PD torque was clipped to the motor's limit", "[pd]") {
  JointActuator a;
  a.kp = 10;
  a.kd = 2;
  a.effort = 5;
  bool at_limit = true;
  CHECK(pd_torque(a, 0.3, 0.1, 0.5, at_limit) == Approx(1.0));
  CHECK_FALSE(at_limit);
  CHECK(pd_torque(a, 0.5, 0.0, 0.0, at_limit) == Approx(5.0));  // exactly the limit: not clipped
  CHECK_FALSE(at_limit);
  CHECK(pd_torque(a, 2.0, 0.0, 0.0, at_limit) == Approx(5.0));
  CHECK(at_limit);
  CHECK(pd_torque(a, -2.0, 0.0, 0.0, at_limit) == Approx(-5.0));
  CHECK(at_limit);
  // On the torque-speed line: 60 (1 - 15 / 20) = 15 is the most it gives at 15 rad/s.
  a.kp = 1000;
  a.kd = 0;
  a.effort = 30;
  a.saturation = 60;
  a.velocity_limit = 20;
  CHECK(pd_torque(a, 0.01, 0, 15, at_limit) == Approx(10.0));
  CHECK_FALSE(at_limit);
  CHECK(pd_torque(a, 0.02, 0, 15, at_limit) == Approx(15.0));
  CHECK(at_limit);
}

TEST_CASE("motor friction and passive damping oppose the motion", "[pd]") {
  JointActuator a;
  a.effort = 10;
  a.static_friction = 0.3;
  a.dynamic_friction = 0.02;
  a.damping = 0.1;
  const double qdot = 0.5;
  CHECK(pd_torque(a, 0, 0, qdot) ==
        Approx(-0.3 * std::tanh(qdot / kFrictionActivationVelocity) - (0.02 + 0.1) * qdot));
  CHECK(pd_torque(a, 0, 0, 0) == Approx(0.0).margin(1e-12));
}

TEST_CASE("a PD step response settles on the target", "[pd]") {
  SceneSpec scene = ogmp::test::at_task_clock({});
  scene.robot = load_robot(test::data("pendulum.toml"));
  scene.fixed_base = true;
  auto robot = std::make_shared<RobotModel>(*scene.robot);
  robot->actuators[0].kp = 40;  // I_pivot = 0.251 kg m^2: omega_n = 12.6 rad/s, zeta = 0.4
  robot->actuators[0].kd = 2.5;
  robot->default_joint_pos(0) = 0;
  scene.robot = robot;
  WorldPool pool(scene, 1, 1);
  const double target = 0.3;
  const RowArrayXXf targets = RowArrayXXf::Constant(1, 1, float(target));
  double peak = 0;
  for (int k = 0; k < 60; ++k) {  // 2 s
    pool.step(targets);
    peak = std::max(peak, double(pool.state().joint_pos(0, 0)));
  }
  // At rest the spring holds gravity: 40 (0.3 - q) = m g d sin(q), solved by fixed point.
  double q_ss = target;
  for (int i = 0; i < 50; ++i) q_ss = target - 1.0 * 9.81 * 0.5 * std::sin(q_ss) / 40;
  CHECK(pool.state().joint_pos(0, 0) == Approx(q_ss).margin(0.005));
  CHECK(std::fabs(pool.state().joint_vel(0, 0)) < 0.01);
  CHECK(peak > q_ss);           // underdamped: it overshoots ...
  CHECK(peak < target + 0.15);  // ... but not wildly
}
