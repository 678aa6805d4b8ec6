// WorldPool: bitwise determinism across thread counts, masked resets with placements and
// randomisation, refused non-finite actions, unstable worlds reset without touching the others,
// contact onsets and foot contacts, actuators at their torque limit, and the state layout.
#include "engine/world_pool.hpp"

#include <tbb/global_control.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "common/error.hpp"
#include "engine/bullet_world.hpp"
#include "pool_fixture.hpp"

using namespace ogmp::engine;
using namespace ogmp::engine::test;
using ogmp::test::task_scene;

namespace {

constexpr double kWiggle = 0.3;  // rad

PoolState run(int threads, int envs, int steps,
              ContactSolverKind solver = ContactSolverKind::kBullet) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  SceneSpec scene = randomised_scene("unitree_g1", "soccer_ball");
  scene.contact_solver = solver;
  WorldPool pool(scene, envs, 1234);
  const EnvMask every_third = every(envs, 3, 0);
  for (int k = 0; k < steps; ++k) {
    pool.step(wiggle(pool, k, kWiggle));
    if (k == steps / 2) pool.reset(every_third);  // resets draw from the per-env streams
  }
  return pool.state();
}

}  // namespace

TEST_CASE("the same seed gives bitwise-identical states on 1 and 2 threads", "[pool]") {
  const ContactSolverKind solver = GENERATE(ContactSolverKind::kBullet, ContactSolverKind::kShared);
  INFO("contact solver " << contact_solver_name(solver));
  const PoolState one = run(1, 24, 20, solver), two = run(2, 24, 20, solver);
  CHECK(same_bits(one.base_pos, two.base_pos));
  CHECK(same_bits(one.base_quat, two.base_quat));
  CHECK(same_bits(one.base_lin_vel, two.base_lin_vel));
  CHECK(same_bits(one.base_ang_vel, two.base_ang_vel));
  CHECK(same_bits(one.joint_pos, two.joint_pos));
  CHECK(same_bits(one.joint_vel, two.joint_vel));
  CHECK(same_bits(one.joint_torque, two.joint_torque));
  CHECK(same_bits(one.object_pos, two.object_pos));
  CHECK(same_bits(one.object_lin_vel, two.object_lin_vel));
  CHECK(same_bits(one.foot_contact, two.foot_contact));
  CHECK(same_bits(one.contact_onsets, two.contact_onsets));
}

TEST_CASE("reset restores the masked envs only, with their placements", "[pool]") {
  SceneSpec scene = task_scene("berkeley_humanoid", "soccer_ball");
  scene.joint_offset_range = 0.05;
  WorldPool pool(scene, 4, 5);
  const RobotModel& robot = pool.robot();
  for (int k = 0; k < 10; ++k) pool.step(wiggle(pool, k, kWiggle));
  const PoolState before = pool.state();

  EnvMask mask = EnvMask::Zero(4);
  mask(1) = mask(3) = true;
  std::vector<ResetPlacement> at(4);
  at[1].position = Eigen::Vector3f(2.0f, 1.0f, 0.07f);
  at[3].position = Eigen::Vector3f(-1.0f, 0.5f, 0.07f);
  at[3].yaw = 1.0f;
  at[3].base_velocity = Eigen::Vector3f(0.8f, -0.25f, 0.0f);
  pool.reset(mask, at);
  const PoolState& s = pool.state();

  for (int i : {0, 2}) {  // untouched
    CHECK(same_bits(RowArrayXXf(s.joint_pos.row(i)), RowArrayXXf(before.joint_pos.row(i))));
    CHECK(s.object_pos.row(i).isApprox(before.object_pos.row(i)));
  }
  for (int i : {1, 3}) {
    CHECK(s.base_pos(i, 0) == Approx(0).margin(1e-6));
    CHECK(s.base_pos(i, 2) == Approx(robot.spawn_height).margin(1e-6));
    // Env 3's base starts moving at its placement's velocity, in the world and the base frame
    // (the base faces +x at a reset), without turning.
    for (int k = 0; k < 3; ++k) {
      CHECK(s.base_lin_vel(i, k) == Approx(at[i].base_velocity[k]).margin(1e-6));
      CHECK(s.base_lin_vel_local(i, k) == Approx(at[i].base_velocity[k]).margin(1e-6));
    }
    CHECK(s.base_ang_vel.row(i).abs().maxCoeff() == Approx(0).margin(1e-6));
    CHECK(s.joint_vel.row(i).abs().maxCoeff() == Approx(0).margin(1e-6));
    CHECK(s.object_lin_vel.row(i).abs().maxCoeff() == Approx(0).margin(1e-6));
    const Eigen::ArrayXf offsets =
        s.joint_pos.row(i).transpose() - robot.default_joint_pos.cast<float>().array();
    CHECK(offsets.abs().maxCoeff() <= 0.05f + 1e-6f);
    CHECK(offsets.abs().maxCoeff() > 0.0f);  // randomised
    CHECK(s.object_pos.row(i).matrix().isApprox(at[i].position.transpose(), 1e-6f));
    CHECK(s.engine_reset(i) == 0);
  }
  // yaw 1 rad about z: quaternion (cos 0.5, 0, 0, sin 0.5).
  CHECK(s.object_quat(3, 0) == Approx(std::cos(0.5)).margin(1e-6));
  CHECK(s.object_quat(3, 3) == Approx(std::sin(0.5)).margin(1e-6));
  CHECK(pool.counters().resets == 2);
  // Env 1 and env 3 drew different offsets (independent streams).
  CHECK_FALSE(s.joint_pos.row(1).isApprox(s.joint_pos.row(3)));
}

TEST_CASE("ResetPlacement::along puts the object at a distance and heading", "[pool]") {
  const ResetPlacement p = ResetPlacement::along(2.0, M_PI / 2, 0.07);
  CHECK(p.position.x() == Approx(0).margin(1e-6));
  CHECK(p.position.y() == Approx(2.0));
  CHECK(p.position.z() == Approx(0.07));
  CHECK(p.yaw == Approx(M_PI / 2));
}

TEST_CASE("a non-finite joint target is refused with the env and joint named", "[pool]") {
  WorldPool pool(task_scene("hector_v1"), 3, 1);
  RowArrayXXf t = wiggle(pool, 0, kWiggle);
  t(2, 4) = std::numeric_limits<float>::quiet_NaN();
  const PoolState before = pool.state();
  REQUIRE_THROWS_WITH(pool.step(t), Catch::Contains("env 2") && Catch::Contains("'L_toe_joint'"));
  CHECK(pool.counters().steps == 0);  // nothing was stepped
  CHECK(same_bits(pool.state().joint_pos, before.joint_pos));
  REQUIRE_THROWS_WITH(pool.step(RowArrayXXf::Zero(2, 10)), Catch::Contains("(3 x 10)"));
}

TEST_CASE("an unstable world is reset and counted without poisoning the others", "[pool]") {
  WorldPool pool(task_scene("hector_v1"), 3, 1);
  const RowArrayXXf t = wiggle(pool, 0, kWiggle);
  pool.step(t);
  // Inject a fault into env 1's Bullet state.
  pool.env_world(1).robot().setBaseVel(btVector3(std::numeric_limits<btScalar>::quiet_NaN(), 0, 0));
  pool.step(t);
  const PoolState& s = pool.state();
  CHECK(s.engine_reset(1) == 1);
  CHECK(s.engine_reset(0) == 0);
  CHECK(s.engine_reset(2) == 0);
  CHECK(pool.counters().unstable_resets == 1);
  CHECK(s.base_pos(1, 2) == Approx(pool.robot().spawn_height).margin(1e-6));
  CHECK(s.base_pos.allFinite());
  CHECK(s.joint_pos.allFinite());
  for (int k = 0; k < 5; ++k) pool.step(t);  // and it keeps going
  CHECK(pool.state().base_pos.allFinite());
  CHECK(pool.counters().unstable_resets == 1);
}

TEST_CASE("touching the ball counts one contact onset, and feet report ground contact", "[pool]") {
  SceneSpec scene = task_scene("unitree_h1", "soccer_ball");
  WorldPool pool(scene, 2, 1);
  // Env 0: the ball drops onto the left foot's toe; env 1: the ball lies 2 m away.
  std::vector<ResetPlacement> at(2);
  at[0].position = Eigen::Vector3f(0.1f, 0.2f, 0.2f);
  at[1].position = Eigen::Vector3f(2.0f, 0.0f, 0.07f);
  pool.reset(EnvMask::Ones(2), at);
  RowArrayXXf t(2, pool.num_joints());
  for (int j = 0; j < pool.num_joints(); ++j)
    t.col(j).setConstant(float(pool.robot().default_joint_pos(j)));
  int onsets0 = 0, onsets1 = 0;
  for (int k = 0; k < 30; ++k) {
    pool.step(t);
    onsets0 += pool.state().contact_onsets(0);
    onsets1 += pool.state().contact_onsets(1);
  }
  CHECK(onsets0 >= 1);
  CHECK(onsets1 == 0);
  CHECK(pool.state().object_contact(1) == 0);
  CHECK(pool.state().foot_contact(1, 0) == 1);
  CHECK(pool.state().foot_contact(1, 1) == 1);
}

TEST_CASE("joint_at_limit flags the actuators whose PD torque was clipped, and a reset clears it",
          "[pool]") {
  WorldPool pool(task_scene("berkeley_humanoid"), 2, 1);
  const RobotModel& robot = pool.robot();
  const int J = pool.num_joints(), knee = 3;  // LL_KFE: kp 100, effort 30 N·m, range 0..2.09
  REQUIRE(robot.joint_names[knee] == "LL_KFE");
  RowArrayXXf t(2, J);
  for (int j = 0; j < J; ++j) t.col(j).setConstant(float(robot.default_joint_pos(j)));
  // Env 1 asks its left knee for -2 rad, two radians past its limit: 100 x 2 N·m > 30.
  t(1, knee) = -2.0f;
  const PoolState& s = pool.state();
  for (int k = 0; k < 10; ++k) {
    pool.step(t);
    INFO("step " << k);
    CHECK(s.joint_at_limit(1, knee) == 1);
    // Standing at the default pose asks for a few N·m at most.
    if (k >= 5) CHECK(s.joint_at_limit.row(0).sum() == 0);
    // Once the knee rests on its range's end, what it applies is the effort limit, give or take
    // its friction (0.8 N·m static). (While it swings faster than the motor's no-load speed,
    // the torque-speed line is the limit, down to 0.)
    if (k >= 5)
      CHECK(std::abs(std::abs(s.joint_torque(1, knee)) - robot.actuators[knee].effort) < 1.0);
  }
  pool.reset(EnvMask::Ones(2));
  CHECK(s.joint_at_limit.row(1).sum() == 0);
}

TEST_CASE("state arrays are (N x k), one row per env", "[pool]") {
  WorldPool pool(task_scene("unitree_g1", "box_1m"), 5, 1);
  const PoolState& s = pool.state();
  CHECK(s.base_pos.rows() == 5);
  CHECK(s.base_quat.cols() == 4);
  CHECK(s.joint_pos.rows() == 5);
  CHECK(s.joint_pos.cols() == 23);
  CHECK(s.foot_contact.cols() == 2);
  CHECK(s.projected_gravity(0, 2) == Approx(-1.0).margin(1e-6));
  CHECK(s.object_pos(0, 2) == Approx(0.5).margin(1e-6));  // the 1 m box rests on the ground
  // Row-major: env 1's joints follow env 0's in memory.
  CHECK(&s.joint_pos(1, 0) == &s.joint_pos(0, 0) + 23);
  CHECK(pool.env_dt() == Approx(4.0 / 120.0));
}

TEST_CASE("the benchmark physics levers reach Bullet, and bad values are refused", "[pool]") {
  // solver_iterations and contact_processing_threshold exist for `ogmp bench mujoco`: each must
  // change what Bullet computes (or the timing it reports would be of the default physics).
  auto final_state = [](const SceneSpec& scene) {
    WorldPool pool(scene, 4, 1);  // standing on the default pose after the drop at reset
    RowArrayXXf hold(pool.num_envs(), pool.num_joints());
    for (int i = 0; i < pool.num_envs(); ++i)
      hold.row(i) = pool.robot().default_joint_pos.cast<float>().transpose();
    for (int k = 0; k < 30; ++k) pool.step(hold);
    return pool.state();
  };
  const SceneSpec base = task_scene("berkeley_humanoid", "soccer_ball");
  const PoolState reference = final_state(base);
  SceneSpec fewer = base;
  fewer.solver_iterations = 3;
  SceneSpec threshold = base;
  threshold.contact_processing_threshold = 0.0;
  for (const SceneSpec& changed : {fewer, threshold}) {
    const PoolState s = final_state(changed);
    CHECK_FALSE(same_bits(s.base_pos, reference.base_pos));
    for (int i = 0; i < 4; ++i) CHECK(s.base_pos(i, 2) > 0.7 * base.robot->nominal_height);
  }
  SceneSpec bad = base;
  bad.solver_iterations = 0;
  REQUIRE_THROWS_WITH(WorldPool(bad, 1, 1),
                      Catch::Contains("solver_iterations must be at least 1"));
  bad = base;
  bad.contact_processing_threshold = -0.01;
  REQUIRE_THROWS_WITH(WorldPool(bad, 1, 1),
                      Catch::Contains("contact_processing_threshold must be >= 0"));
  // The ogmp solver's own options mean nothing to Bullet's: refused there, not ignored.
  bad = base;
  bad.contact_solver = ContactSolverKind::kBullet;
  bad.shared_solver.reduction = true;
  REQUIRE_THROWS_WITH(WorldPool(bad, 1, 1), Catch::Contains("contact reduction needs"));
  bad.shared_solver.reduction = false;
  bad.shared_solver.warm_start = 0.85f;
  REQUIRE_THROWS_WITH(
      WorldPool(bad, 1, 1),
      Catch::Contains("warm starting") && Catch::Contains("needs the \"ogmp\" contact solver"));
}

TEST_CASE("a scene without a physics clock is refused: SceneSpec has no default of its own",
          "[pool]") {
  // The clock is the tasks' ([env] physics_dt, decimation); a pool built without it must not
  // run at some engine default.
  const SceneSpec unset = make_scene("hector_v1");
  CHECK(unset.physics_dt == 0);
  CHECK(unset.decimation == 0);
  CHECK_THROWS_WITH(WorldPool(unset, 1, 1),
                    "WorldPool: the scene's physics clock is unset or invalid (physics_dt = "
                    "0.000000 s, decimation = 0): set both, as a task's [env] physics_dt and "
                    "decimation do");
  SceneSpec no_substeps = task_scene("hector_v1");
  no_substeps.decimation = 0;
  CHECK_THROWS_WITH(WorldPool(no_substeps, 1, 1), Catch::Contains("decimation = 0"));
  // The tests' clock is the TOML's: 120 Hz physics, 4 substeps per control step.
  const SceneSpec clocked = task_scene("hector_v1");
  CHECK(clocked.physics_dt == 1.0 / 120.0);
  CHECK(clocked.decimation == 4);
}

TEST_CASE("a pool too large for memory is refused with its estimate before any world is built",
          "[pool]") {
  // 2^30 envs used to end in "unexpected error: std::bad_alloc" (or the OOM killer).
  CHECK_THROWS_WITH(
      WorldPool(task_scene("hector_v1"), 1 << 30, 1),
      Catch::Matchers::Contains("the world pool (env.num_envs) needs about") &&
          Catch::Matchers::Contains("1073741824 envs x at least 100 kB per Bullet world"));
}
