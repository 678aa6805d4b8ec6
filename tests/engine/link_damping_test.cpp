// Body damping (engine/link_damping.hpp) against its closed forms on the test pendulum, the
// robot file's [link_damping] table, and the scene switch that applies it.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "common/files.hpp"
#include "engine/asset_files.hpp"
#include "engine/bullet_world.hpp"
#include "engine/world_pool.hpp"
#include "test_paths.hpp"
#include "tests/support/task_scene.hpp"

using namespace ogmp;
using namespace ogmp::engine;
using Catch::Matchers::Contains;

namespace {

// The pendulum's robot file with `extra` appended (its URDF beside it).
std::shared_ptr<const RobotModel> pendulum_with(const std::string& extra) {
  const std::string path = engine::test::data("pendulum.toml");
  return robot_from_config(Config::from_string(read_file(path) + "\n" + extra, path), path,
                           "default");
}

// The pendulum without gravity, its body damping applied; `armature` on its hinge.
SceneSpec damped_pendulum(double linear, double angular, bool pinned, double armature = 0) {
  SceneSpec scene = ogmp::test::at_task_clock({});
  // pendulum.toml ends in its hinge's [actuators] table.
  auto robot = std::make_shared<RobotModel>(
      *pendulum_with("armature = " + std::to_string(armature) + "\n[link_damping]\nlinear = " +
                     std::to_string(linear) + "\nangular = " + std::to_string(angular) + "\n"));
  // Start tilted, so that a force put in the wrong frame would not point along the motion.
  robot->default_joint_pos(0) = -0.4;
  scene.robot = robot;
  scene.fixed_base = pinned;
  scene.gravity = Eigen::Vector3d::Zero();
  scene.link_damping = true;
  return scene;
}

// Swings the pinned pendulum from omega0 for one second; returns the hinge speed.
double swing_for_a_second(const SceneSpec& scene, double omega0) {
  WorldPool pool(scene, 1, 1);
  pool.env_world(0).robot().setJointVel(0, btScalar(omega0));
  const RowArrayXXf targets = RowArrayXXf::Zero(1, 1);  // kp = kd = 0: no torque
  const int steps = int(std::lround(1.0 / (scene.physics_dt * scene.decimation)));
  for (int k = 0; k < steps; ++k) pool.step(targets);
  return pool.state().joint_vel(0, 0);
}

// (1 - c dt)^n: what an explicit force -c v gives after n substeps of dt (Bullet integrates
// velocities explicitly), e^(-c t) to first order in dt.
double explicit_decay(double c, const SceneSpec& scene, double seconds) {
  const int n = int(std::lround(seconds / scene.physics_dt));
  return std::pow(1.0 - c * scene.physics_dt, n);
}

}  // namespace

TEST_CASE("body damping slows a swinging link at the rate its closed form gives", "[physics]") {
  // The bob (m = 1 kg, centre of mass l = 0.5 m below the hinge, I_c = 1e-3 kg m^2) swings at
  // omega: its centre moves at l omega. Linear damping d gives a torque -d m l^2 omega about the
  // hinge and angular damping d' a torque -d' I_c omega, so omega decays at
  //   c = (d m l^2 + d' I_c) / (I_c + m l^2)   (= d when d = d'),
  // whatever the angle (it starts at -0.4 rad and travels 0.2 rad).
  const double m = 1.0, l = 0.5, I_c = 1e-3, I_pivot = I_c + m * l * l, omega0 = 0.2;
  const struct {
    double linear, angular;
  } cases[] = {{1.0, 1.0}, {1.0, 0.0}, {0.0, 50.0}, {0.0, 0.0}};
  for (const auto& k : cases) {
    INFO("linear " << k.linear << ", angular " << k.angular);
    const SceneSpec scene = damped_pendulum(k.linear, k.angular, /*pinned=*/true);
    const double c = (k.linear * m * l * l + k.angular * I_c) / I_pivot;
    CHECK(swing_for_a_second(scene, omega0) ==
          Approx(omega0 * explicit_decay(c, scene, 1.0)).epsilon(1e-3));
  }
  // The cases are told apart at the tolerance of 0.1 %: 1.0 / 0.0 decays at 0.996 / s, 0.4 %
  // slower than 1.0 / 1.0, and 0 / 50 at 0.2 / s.

  // A rotor on the hinge (armature a) adds to what the damping decelerates but is not damped
  // itself (a joint-space inertia in PhysX and MuJoCo): c = (d m l^2 + d' I_c) / (I_pivot + a).
  const double a = 0.05;
  const SceneSpec scene = damped_pendulum(1.0, 1.0, /*pinned=*/true, a);
  const double c = (m * l * l + I_c) / (I_pivot + a);
  CHECK(swing_for_a_second(scene, omega0) ==
        Approx(omega0 * explicit_decay(c, scene, 1.0)).epsilon(1e-3));
}

TEST_CASE("body damping decays a free robot's drift as exp(-d t)", "[physics]") {
  // Unpinned and drifting, every link moves at v: each feels -d m v at its centre of mass, so the
  // whole robot decelerates as one body, without turning.
  const double d = 2.0, v0 = 1.5;
  const SceneSpec scene = damped_pendulum(d, d, /*pinned=*/false);
  WorldPool pool(scene, 1, 1);
  std::vector<ResetPlacement> at(1);
  at[0].position = Eigen::Vector3f(0, 0, 3);
  at[0].base_velocity = Eigen::Vector3f(float(v0), 0, 0);
  pool.reset(EnvMask::Ones(1), at);
  REQUIRE(pool.state().base_lin_vel(0, 0) == Approx(v0));
  const RowArrayXXf targets = RowArrayXXf::Zero(1, 1);
  const int steps = 15;  // 0.5 s
  for (int k = 0; k < steps; ++k) pool.step(targets);
  const double seconds = steps * scene.decimation * scene.physics_dt;
  CHECK(pool.state().base_lin_vel(0, 0) ==
        Approx(v0 * explicit_decay(d, scene, seconds)).epsilon(1e-3));
  CHECK(pool.state().base_lin_vel(0, 0) == Approx(v0 * std::exp(-d * seconds)).epsilon(0.01));
  CHECK(std::fabs(pool.state().base_lin_vel(0, 1)) < 1e-5);
  CHECK(std::fabs(pool.state().base_lin_vel(0, 2)) < 1e-5);
  CHECK(std::fabs(pool.state().joint_vel(0, 0)) < 1e-4);
}

TEST_CASE("body damping applies only where the scene asks for it", "[physics]") {
  // Scenes (tests, benchmarks, the MuJoCo peer) keep the bare dynamics unless told; the tasks
  // set the switch from env.link_damping.
  CHECK_FALSE(SceneSpec{}.link_damping);
  SceneSpec scene = damped_pendulum(1.0, 1.0, /*pinned=*/true);
  scene.link_damping = false;
  CHECK(swing_for_a_second(scene, 0.2) == Approx(0.2).epsilon(1e-5));
}

TEST_CASE("robot files give body damping in a [link_damping] table", "[assets]") {
  // G1's is the reference's (Isaac Lab's body damping 1.0 / 1.0); the other robots have none.
  const auto g1 = load_robot("unitree_g1");
  CHECK(g1->link_linear_damping == 1.0);
  CHECK(g1->link_angular_damping == 1.0);
  for (const char* robot : {"berkeley_humanoid", "hector_v1", "unitree_h1"}) {
    INFO(robot);
    const auto r = load_robot(robot);
    CHECK(r->link_linear_damping == 0.0);
    CHECK(r->link_angular_damping == 0.0);
  }
  const auto p = pendulum_with("[link_damping]\nlinear = 0.5\nangular = 2.0\n");
  CHECK(p->link_linear_damping == 0.5);
  CHECK(p->link_angular_damping == 2.0);

  CHECK_THROWS_WITH(pendulum_with("[link_damping]\nlinear = 0.5\n"),
                    Contains("pendulum.toml") && Contains("angular"));
  CHECK_THROWS_WITH(pendulum_with("[link_damping]\nlinear = 0.5\nangular = 1\nlinaer = 1\n"),
                    Contains("pendulum.toml") && Contains("linaer"));
  CHECK_THROWS_WITH(pendulum_with("[link_damping]\nlinear = -1.0\nangular = 1.0\n"),
                    Contains("link_damping.linear"));
  CHECK_THROWS_WITH(pendulum_with("[link_damping]\nlinear = 1.0\nangular = 500.0\n"),
                    Contains("link_damping.angular"));
}
