// Physics against analytic results: free fall, a pendulum's small-angle period, ball drag,
// rolling resistance, a joint held at its limit, and the slope terrain.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "engine/bullet_world.hpp"
#include "engine/world_pool.hpp"
#include "test_paths.hpp"
#include "tests/support/task_scene.hpp"

using namespace ogmp::engine;

namespace {

constexpr double kG = 9.81;

SceneSpec pendulum_scene() {
  SceneSpec scene = ogmp::test::at_task_clock({});
  scene.robot = load_robot(test::data("pendulum.toml"));
  scene.fixed_base = true;
  return scene;
}

RowArrayXXf hold(const WorldPool& pool) {
  RowArrayXXf t(pool.num_envs(), pool.num_joints());
  for (int j = 0; j < pool.num_joints(); ++j)
    t.col(j).setConstant(float(pool.robot().default_joint_pos(j)));
  return t;
}

}  // namespace

TEST_CASE("a ball in free fall follows z = z0 - g t^2 / 2", "[physics]") {
  SceneSpec scene = pendulum_scene();
  scene.object = load_object("soccer_ball");
  scene.decimation = 1;
  WorldPool pool(scene, 1, 1);
  std::vector<ResetPlacement> at(1);
  at[0].position = Eigen::Vector3f(3, 0, 5);
  pool.reset(EnvMask::Ones(1), at);
  const RowArrayXXf targets = hold(pool);
  const int n = 60;  // 0.5 s, well before it lands
  for (int k = 0; k < n; ++k) pool.step(targets);
  const double t = n * scene.physics_dt;
  // Bullet integrates semi-implicitly: v_k = -g k dt, z_k = z0 - g dt^2 k (k + 1) / 2, which is
  // the analytic curve up to g t dt / 2 (2 cm here).
  const double z_discrete = 5.0 - kG * scene.physics_dt * scene.physics_dt * n * (n + 1) / 2.0;
  CHECK(pool.state().object_lin_vel(0, 2) == Approx(-kG * t).epsilon(1e-4));
  CHECK(pool.state().object_pos(0, 2) == Approx(z_discrete).epsilon(1e-4));
  CHECK(pool.state().object_pos(0, 2) ==
        Approx(5.0 - 0.5 * kG * t * t).margin(0.5 * kG * t * scene.physics_dt + 1e-4));
  CHECK(pool.state().object_pos(0, 0) == Approx(3.0));
}

TEST_CASE("a pendulum's period matches the small-angle formula within 1%", "[physics]") {
  SceneSpec scene = pendulum_scene();
  scene.decimation = 1;  // sample every substep for the zero crossings
  WorldPool pool(scene, 1, 1);
  const UrdfModel& m = pool.robot().urdf;
  // Physical pendulum: T = 2 pi sqrt(I_pivot / (m g d)), I_pivot = I_com + m d^2.
  const double mass = m.links[1].mass, d = -m.links[1].com.z(), I_com = m.links[1].inertia(1, 1);
  const double period = 2 * M_PI * std::sqrt((I_com + mass * d * d) / (mass * kG * d));
  REQUIRE(pool.state().joint_pos(0, 0) == Approx(0.05));  // released at 0.05 rad, from rest

  const RowArrayXXf targets = RowArrayXXf::Zero(1, 1);  // kp = kd = 0: no torque
  std::vector<double> crossings;  // downward zero crossings, linearly interpolated
  double prev = pool.state().joint_pos(0, 0);
  for (int k = 1; k <= int(6 * period / scene.physics_dt); ++k) {
    pool.step(targets);
    const double q = pool.state().joint_pos(0, 0);
    if (prev > 0 && q <= 0) crossings.push_back((k - 1 + prev / (prev - q)) * scene.physics_dt);
    prev = q;
  }
  REQUIRE(crossings.size() >= 5);
  const double measured = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  CHECK(measured == Approx(period).epsilon(0.01));
}

TEST_CASE("a joint driven past its limit is held at the limit", "[physics]") {
  SceneSpec scene = pendulum_scene();
  auto robot = std::make_shared<RobotModel>(*scene.robot);
  robot->actuators[0].kp = 200;  // drives towards 1.5 rad; the URDF limit is 0.6
  robot->actuators[0].kd = 5;
  scene.robot = robot;
  WorldPool pool(scene, 1, 1);
  const RowArrayXXf targets = RowArrayXXf::Constant(1, 1, 1.5f);
  double max_q = 0;
  for (int k = 0; k < 60; ++k) {
    pool.step(targets);
    max_q = std::max(max_q, double(pool.state().joint_pos(0, 0)));
  }
  CHECK(pool.state().joint_torque(0, 0) == Approx(50.0));  // saturated at the effort limit
  CHECK(pool.state().joint_pos(0, 0) == Approx(0.6).margin(0.01));
  CHECK(max_q < 0.6 + 0.05);  // the soft (Baumgarte) limit gives a little on impact
  CHECK(std::fabs(pool.state().joint_vel(0, 0)) < 0.05);
}

TEST_CASE("ball drag slows horizontal flight as F = -0.5 v|v|", "[physics]") {
  SceneSpec scene = pendulum_scene();
  scene.object = load_object("soccer_ball");
  scene.gravity = Eigen::Vector3d::Zero();  // isolate the drag
  WorldPool pool(scene, 1, 1);
  std::vector<ResetPlacement> at(1);
  at[0].position = Eigen::Vector3f(0, 0, 3);
  pool.reset(EnvMask::Ones(1), at);
  const double v0 = 4.0, c = scene.object->drag_coefficient,
               mass = scene.object->urdf.bodies[0].mass;
  pool.env_world(0).object()->setLinearVelocity(btVector3(btScalar(v0), btScalar(-v0), 0));
  const RowArrayXXf targets = hold(pool);
  const int n = 15;  // 0.5 s
  for (int k = 0; k < n; ++k) pool.step(targets);
  // m dv/dt = -c v|v|  =>  v(t) = v0 / (1 + c v0 t / m), per axis.
  const double t = n * scene.decimation * scene.physics_dt;
  const double v = v0 / (1 + c * v0 * t / mass);
  CHECK(pool.state().object_lin_vel(0, 0) == Approx(v).epsilon(0.01));
  CHECK(pool.state().object_lin_vel(0, 1) == Approx(-v).epsilon(0.01));
  CHECK(pool.state().object_lin_vel(0, 2) == Approx(0.0).margin(1e-6));
}

TEST_CASE("the slope terrain lifts what rests on its ramp", "[physics]") {
  SceneSpec scene = pendulum_scene();
  scene.object = load_object("box_0p5m");
  scene.terrain = load_terrain("slope");
  WorldPool pool(scene, 1, 1);
  // 1 m up the incline from its start: the ramp surface is at (x - start) tan(angle).
  const double x = scene.terrain.slope_start + 1.0 * std::cos(scene.terrain.slope_angle);
  const double ground = (x - scene.terrain.slope_start) * std::tan(scene.terrain.slope_angle);
  std::vector<ResetPlacement> at(1);
  at[0].position = Eigen::Vector3f(float(x), 0, float(ground + 0.5));
  pool.reset(EnvMask::Ones(1), at);
  const RowArrayXXf targets = hold(pool);
  for (int k = 0; k < 30; ++k) pool.step(targets);
  // The box (friction 0.5 > tan 10 deg) settles on the incline, well above the flat ground.
  CHECK(pool.state().object_pos(0, 2) > ground + 0.2);
  CHECK(pool.state().object_pos(0, 2) < ground + 0.4);
}

namespace {

// A ball rolling without slip along +x on the flat ground at v0, drag off (to isolate the
// rolling resistance), with rolling resistance coefficient c_rr. Returns x and v_x every step.
struct Roll {
  std::vector<double> x, v;
};
Roll roll_ball(double c_rr, double v0, int steps,
               ContactSolverKind solver = ContactSolverKind::kBullet) {
  SceneSpec scene = pendulum_scene();
  scene.contact_solver = solver;
  auto ball = std::make_shared<ObjectSpec>(*load_object("soccer_ball"));
  ball->drag_coefficient = 0;
  ball->rolling_resistance = c_rr;
  scene.object = ball;
  WorldPool pool(scene, 1, 1);
  std::vector<ResetPlacement> at(1);
  at[0].position = Eigen::Vector3f(0, 2, float(ball->radius));  // resting on the ground
  pool.reset(EnvMask::Ones(1), at);
  btRigidBody& body = *pool.env_world(0).object();
  body.setLinearVelocity(btVector3(btScalar(v0), 0, 0));
  body.setAngularVelocity(btVector3(0, btScalar(v0 / ball->radius), 0));  // rolling: v = w r
  const RowArrayXXf targets = hold(pool);
  Roll out;
  for (int k = 0; k < steps; ++k) {
    pool.step(targets);
    out.x.push_back(pool.state().object_pos(0, 0));
    out.v.push_back(pool.state().object_lin_vel(0, 0));
  }
  return out;
}

}  // namespace

TEST_CASE("rolling resistance decelerates a rolling ball at C_rr g / (1 + I / (m r^2)) to rest",
          "[physics]") {
  const auto ball = load_object("soccer_ball");
  REQUIRE(ball->radius == Approx(0.07));
  const double mass = ball->urdf.bodies[0].mass, r = ball->radius;
  const double inertia = ball->urdf.bodies[0].principal_inertia.x();  // solid sphere, 2/5 m r^2
  const double c_rr = 0.05, v0 = 0.8, dt = 4 * (1.0 / 120);           // the task clock
  // The torque C_rr m g r against the rolling; rolling without slip, m a r + I a / r = torque.
  const double a = c_rr * kG / (1 + inertia / (mass * r * r));
  REQUIRE(a == Approx(0.3504).epsilon(1e-3));
  const Roll free_roll = roll_ball(0.0, v0, 150);
  const Roll resisted = roll_ball(c_rr, v0, 150);  // 5 s, the ball stops after v0 / a = 2.28 s
  // Without it (and without drag) the ball rolls on at v0.
  CHECK(free_roll.v.back() == Approx(v0).epsilon(1e-3));
  // With it: v = v0 - a t until it rests, after v0^2 / (2 a) = 0.913 m.
  for (int k : {14, 29, 44}) {  // 0.5, 1.0, 1.5 s
    CAPTURE(k);
    CHECK(resisted.v[size_t(k)] == Approx(v0 - a * (k + 1) * dt).margin(0.01));
  }
  CHECK(resisted.x.back() == Approx(v0 * v0 / (2 * a)).epsilon(0.02));
  // At rest, and it stays there: the torque is bounded by what stops the spin.
  for (size_t k = 90; k < 150; ++k) CHECK(std::fabs(resisted.v[k]) < 1e-3);
  CHECK(resisted.x.back() - resisted.x[90] == Approx(0.0).margin(1e-3));
  // The ball's ground contact is a rigid-body one, which both contact solvers leave to Bullet.
  const Roll shared = roll_ball(c_rr, v0, 150, ContactSolverKind::kShared);
  CHECK(shared.x == resisted.x);
  CHECK(shared.v == resisted.v);
}

TEST_CASE("rolling resistance does nothing to a ball in the air", "[physics]") {
  SceneSpec scene = pendulum_scene();
  scene.object = load_object("soccer_ball_rolling");
  REQUIRE(scene.object->rolling_resistance > 0);
  WorldPool pool(scene, 1, 1);
  std::vector<ResetPlacement> at(1);
  at[0].position = Eigen::Vector3f(0, 0, 3);
  pool.reset(EnvMask::Ones(1), at);
  pool.env_world(0).object()->setAngularVelocity(btVector3(0, 10, 0));
  const RowArrayXXf targets = hold(pool);
  for (int k = 0; k < 15; ++k) pool.step(targets);  // 0.5 s: it falls 1.2 m, far from the ground
  REQUIRE(pool.state().object_pos(0, 2) > 1.5);
  CHECK(pool.env_world(0).object()->getAngularVelocity().y() == Approx(10.0).epsilon(1e-5));
}
