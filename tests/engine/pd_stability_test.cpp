// Explicit PD's period-two bound (engine/pd_stability.hpp): on the test pendulum the analysis
// gives (kp dt^2 + 2 kd dt) / I exactly; in Bullet a velocity perturbation dies out just below
// the bound and grows, flipping sign every substep, just above it (and the pool's chatter
// measure, engine/joint_chatter.hpp, says so); every robot but Berkeley Humanoid's ankle roll is
// below it at its default pose.
#include "engine/pd_stability.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/bullet_world.hpp"
#include "engine/joint_chatter.hpp"
#include "engine/world_pool.hpp"
#include "test_paths.hpp"
#include "tests/support/task_scene.hpp"

using namespace ogmp::engine;

namespace {

// The pendulum rig, pinned, its hinge at the given gains. I about the hinge: 0.001 + 1 x 0.5^2.
constexpr double kPivotInertia = 0.251;

SceneSpec pendulum(double kp, double kd) {
  SceneSpec scene = ogmp::test::at_task_clock({});
  scene.decimation = 1;
  auto robot = std::make_shared<RobotModel>(*load_robot(test::data("pendulum.toml")));
  robot->actuators[0].kp = kp;
  robot->actuators[0].kd = kd;
  robot->actuators[0].effort = 1e6;  // no clip: the linear system
  robot->default_joint_pos(0) = 0;
  scene.robot = robot;
  scene.fixed_base = true;
  return scene;
}

// The pendulum hanging at rest with the PD holding 0, kicked to 0.1 rad/s, stepped 40 substeps:
// the last velocity over the first, how many of the steps flipped its sign, and the pool's
// chatter measure of the last step (rad/s).
void kicked(double kp, double kd, double& growth, int& flips, double& chatter) {
  WorldPool pool(pendulum(kp, kd), 1, 1);
  const RowArrayXXf target = RowArrayXXf::Zero(1, 1);
  pool.step(target);
  btMultiBody& mb = pool.env_world(0).robot();
  mb.setJointVel(0, btScalar(0.1));
  double first = 0.1, last = 0.1, previous = 0.1;
  flips = 0;
  for (int k = 0; k < 40; ++k) {
    pool.step(target);
    last = mb.getJointVel(0);
    flips += last * previous < 0;
    previous = last;
  }
  growth = std::abs(last) / first;
  chatter = pool.state().joint_chatter(0, 0);
}

}  // namespace

TEST_CASE("the chatter measure scores a velocity zigzag and not a smooth motion", "[pd]") {
  ChatterTrace t;
  // Smooth, even fast: a ramp and a constant velocity.
  for (float v : {1.0f, 2.0f, 3.0f, 4.0f, 4.0f, 4.0f}) CHECK(chatter_step(v, t) == 0.0f);
  // Then flipping between -3 and +2: changes -7, +5, -5.
  CHECK(chatter_step(-3.0f, t) == 0.0f);  // -7 after a change of 0: no zigzag yet
  CHECK(chatter_step(2.0f, t) == 5.0f);   // +5 after -7: min(5, 7)
  CHECK(chatter_step(-3.0f, t) == 5.0f);  // -5 after +5
  CHECK(chatter_step(-3.0f, t) == 0.0f);  // still: no change
}

TEST_CASE("the pendulum's bound is (kp dt^2 + 2 kd dt) / I", "[pd][stability]") {
  const SceneSpec scene = pendulum(40, 2.5);
  const double dt = scene.physics_dt;
  const PdStability s = explicit_pd_stability(scene, true);
  REQUIRE(s.joints.size() == 1);
  const double expected = (40 * dt * dt + 2 * 2.5 * dt) / kPivotInertia;
  CHECK(s.lambda == Approx(expected).epsilon(1e-6));
  CHECK(s.joint_lambda[0] == Approx(expected).epsilon(1e-6));
  CHECK(s.mode_share[0] == Approx(1.0));
}

TEST_CASE("in Bullet the pendulum chatters exactly past the bound", "[pd][stability]") {
  // kd alone (and gravity's m g d = 4.9 N·m/rad, 3e-4 of the bound): lambda = 2 kd dt / I.
  const double dt = pendulum(0, 0).physics_dt;
  const double kd_at_bound = 4.0 * kPivotInertia / (2.0 * dt);  // 60.2 N·m·s/rad
  double growth = 0, chatter = 0;
  int flips = 0;
  kicked(0, 0.9 * kd_at_bound, growth, flips, chatter);  // lambda 3.6: mu = 1 - 3.6 / 2 = -0.8
  INFO("lambda 3.6: growth " << growth << ", flips " << flips);
  CHECK(growth < 1e-2);
  CHECK(flips >= 30);  // dying out, but as a period-two oscillation (down to float noise)
  CHECK(chatter < 1e-3);
  kicked(0, 1.1 * kd_at_bound, growth, flips, chatter);  // lambda 4.4: mu = -1.2
  INFO("lambda 4.4: growth " << growth << ", flips " << flips);
  CHECK(growth > 100);
  CHECK(flips >= 38);
  // The measure scores the oscillation's amplitude: the smaller of the last two velocity
  // changes, about 2 |v| for a velocity flipping between +v and -1.2 v.
  CHECK(chatter > 10.0);
  kicked(0, 0.4 * kd_at_bound, growth, flips, chatter);  // lambda 1.6: mu = 0.2, no oscillation
  CHECK(growth < 1e-2);
  CHECK(flips <= 2);
  CHECK(chatter < 1e-3);
}

TEST_CASE("every robot's explicit PD is below the period-two bound at its default pose",
          "[pd][stability][standing]") {
  for (const char* name : {"hector_v1", "unitree_g1", "unitree_h1"}) {
    for (bool fixed_base : {false, true}) {
      const PdStability s = explicit_pd_stability(ogmp::test::task_scene(name), fixed_base);
      INFO(name << (fixed_base ? ", base pinned" : ", base free") << ": lambda " << s.lambda);
      CHECK(s.lambda < 4.0);
    }
  }
  // Berkeley Humanoid's ankle roll (FAA, 20 / 0.3 on a light foot) is past it, and stays so:
  // the committed policies were trained with it, and its 5 N·m effort limit bounds the
  // chatter (docs/robots.md). Nothing else is.
  const PdStability bh = explicit_pd_stability(ogmp::test::task_scene("berkeley_humanoid"), false);
  CHECK(bh.lambda > 4.0);
  for (size_t j = 0; j < bh.joints.size(); ++j) {
    INFO(bh.joints[j] << ": own term " << bh.joint_lambda[j]);
    const bool ankle_roll = bh.joints[j] == "LL_FAA" || bh.joints[j] == "LR_FAA";
    CHECK((bh.joint_lambda[j] < 4.0) != ankle_roll);
  }
}
