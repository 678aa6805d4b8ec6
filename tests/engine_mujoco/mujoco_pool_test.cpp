// The MuJoCo pool (engine_mujoco/mujoco_pool.hpp) fills PoolState as the Bullet pool does: the
// same state after a reset, the robot standing at its default pose under the same PD, a ball
// falling at g, contact flags and onsets counted alike, bitwise the same on 1 and 2 threads; a
// robot without an MJCF, a terrain or checkpoint it does not model are refused by name.
#include "engine_mujoco/mujoco_pool.hpp"

#include <tbb/global_control.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "common/error.hpp"
#include "engine/world_pool.hpp"
#include "engine_mujoco/mjcf_scene.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"
#include "tests/support/task_scene.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
using engine::EnvMask;
using engine::ResetPlacement;
using engine::RowArrayXXf;
using engine_mujoco::MujocoPool;

namespace {

constexpr double kG = 9.81;

RowArrayXXf default_targets(const engine::PhysicsPool& pool) {
  RowArrayXXf t(pool.num_envs(), pool.num_joints());
  for (int j = 0; j < pool.num_joints(); ++j)
    t.col(j).setConstant(float(pool.robot().default_joint_pos(j)));
  return t;
}

}  // namespace

TEST_CASE("after a reset the MuJoCo pool's state is the Bullet pool's", "[mujoco]") {
  engine::SceneSpec scene = test::task_scene("berkeley_humanoid", "soccer_ball");
  scene.joint_offset_range = 0.1;  // the same draws from the same engine streams
  const int n = 3;
  engine::WorldPool bullet(scene, n, 7, 5);
  MujocoPool mujoco(scene, n, 7, 5);
  std::vector<ResetPlacement> at;
  for (int i = 0; i < n; ++i) at.push_back(ResetPlacement::along(1.0 + i, 0.4 * i, 0.07));
  bullet.reset(EnvMask::Ones(n), at);
  mujoco.reset(EnvMask::Ones(n), at);
  const engine::PoolState &b = bullet.state(), &m = mujoco.state();
  CHECK((m.joint_pos == b.joint_pos).all());  // the same doubles, rounded once
  CHECK((m.joint_pos.row(0) != scene.robot->default_joint_pos.cast<float>().transpose().array())
            .any());  // randomised
  CHECK(m.base_pos.isApprox(b.base_pos));
  CHECK(m.base_quat.isApprox(b.base_quat));
  CHECK(m.projected_gravity.isApprox(b.projected_gravity));
  CHECK(m.object_pos.isApprox(b.object_pos));
  CHECK(((m.object_quat - b.object_quat).abs() < 1e-6f).all());
  CHECK((m.joint_vel == 0).all());
  CHECK((m.object_lin_vel == 0).all());
  CHECK((m.object_contact == 0).all());
  CHECK(m.base_pos(2, 2) == Approx(scene.robot->spawn_height));
}

TEST_CASE("the robot stands at its default pose under PD for 2 s in MuJoCo", "[mujoco]") {
  const engine::SceneSpec scene = test::task_scene("berkeley_humanoid", "soccer_ball");
  MujocoPool mujoco(scene, 2, 1);
  engine::WorldPool bullet(scene, 2, 1);
  const RowArrayXXf targets = default_targets(mujoco);
  const int steps = int(std::lround(2.0 / mujoco.env_dt()));  // 60 control steps at 30 Hz
  for (int k = 0; k < steps; ++k) {
    mujoco.step(targets.data());
    bullet.step(targets);
  }
  const engine::PoolState& s = mujoco.state();
  const double nominal = scene.robot->nominal_height;
  for (int e = 0; e < 2; ++e) {
    INFO("env " << e);
    CHECK(s.base_pos(e, 2) > 0.9 * nominal);
    CHECK(std::abs(s.base_pos(e, 2) - bullet.state().base_pos(e, 2)) < 0.03);
    // The default pose leans back by about 9 degrees in both engines (Bullet: g_x = -0.15).
    CHECK(s.projected_gravity(e, 2) < -0.98f);
    CHECK(((s.projected_gravity.row(e) - bullet.state().projected_gravity.row(e)).abs() < 0.05f)
              .all());
    CHECK(std::abs(s.base_pos(e, 0) - bullet.state().base_pos(e, 0)) < 0.02);
    CHECK(((s.joint_pos.row(e) - targets.row(e)).abs() < 0.1f).all());
    CHECK(s.base_lin_vel.row(e).matrix().norm() < 0.05f);
    CHECK(s.foot_contact(e, 0) == 1);
    CHECK(s.foot_contact(e, 1) == 1);
    CHECK(s.object_contact(e) == 0);  // the ball lies 1 m ahead
    CHECK(s.engine_reset(e) == 0);
  }
  CHECK(mujoco.counters().steps == uint64_t(steps));
  CHECK(mujoco.counters().substeps == uint64_t(steps) * 2 * uint64_t(scene.decimation));
  CHECK(mujoco.counters().unstable_resets == 0);
}

TEST_CASE("a ball in free fall in MuJoCo follows z = z0 - g t^2 / 2", "[mujoco][physics]") {
  engine::SceneSpec scene = test::task_scene("berkeley_humanoid", "soccer_ball");
  scene.decimation = 1;
  MujocoPool mujoco(scene, 1, 1);
  std::vector<ResetPlacement> at(1);
  at[0].position = Eigen::Vector3f(3, 0, 5);
  mujoco.reset(EnvMask::Ones(1), at);
  const RowArrayXXf targets = default_targets(mujoco);
  const int n = 60;  // 0.5 s, well before it lands
  for (int k = 0; k < n; ++k) mujoco.step(targets.data());
  const double dt = scene.physics_dt, t = n * dt;
  // MuJoCo's Euler integrator is semi-implicit, as Bullet's: z_k = z0 - g dt^2 k (k + 1) / 2.
  const double z_discrete = 5.0 - kG * dt * dt * n * (n + 1) / 2.0;
  const engine::PoolState& s = mujoco.state();
  CHECK(s.object_lin_vel(0, 2) == Approx(-kG * t).epsilon(1e-6));
  CHECK(s.object_pos(0, 2) == Approx(z_discrete).epsilon(1e-6));
  CHECK(s.object_pos(0, 2) == Approx(5.0 - 0.5 * kG * t * t).margin(0.5 * kG * t * dt + 1e-5));
  CHECK(s.object_pos(0, 0) == Approx(3.0));  // drag acts on horizontal speed only: none here
  CHECK(s.object_quat(0, 0) == Approx(1.0));
}

TEST_CASE("touching the ball counts contact onsets in MuJoCo as in Bullet", "[mujoco]") {
  const engine::SceneSpec scene = test::task_scene("berkeley_humanoid", "soccer_ball");
  // Env 0: the ball drops onto the left leg; env 1: the ball lies 2 m away.
  std::vector<ResetPlacement> at(2);
  at[0].position = Eigen::Vector3f(0.05f, 0.16f, 0.45f);
  at[1].position = Eigen::Vector3f(2.0f, 0.0f, 0.07f);
  engine::WorldPool bullet(scene, 2, 1);
  MujocoPool mujoco(scene, 2, 1);
  bullet.reset(EnvMask::Ones(2), at);
  mujoco.reset(EnvMask::Ones(2), at);
  const RowArrayXXf targets = default_targets(mujoco);
  int onsets_mujoco[2] = {0, 0}, onsets_bullet[2] = {0, 0};
  for (int k = 0; k < 30; ++k) {
    mujoco.step(targets.data());
    bullet.step(targets);
    for (int e = 0; e < 2; ++e) {
      onsets_mujoco[e] += mujoco.state().contact_onsets(e);
      onsets_bullet[e] += bullet.state().contact_onsets(e);
    }
  }
  CHECK(onsets_bullet[0] >= 1);
  CHECK(onsets_mujoco[0] >= 1);
  CHECK(onsets_mujoco[1] == 0);
  CHECK(mujoco.state().object_contact(1) == 0);
  CHECK(mujoco.state().foot_contact(1, 0) == 1);
  CHECK(mujoco.state().foot_contact(1, 1) == 1);
  // The ball rests on the ground 2 m away, its centre about a radius up (soft contact).
  CHECK(mujoco.state().object_pos(1, 2) == Approx(0.07).margin(0.003));
}

TEST_CASE("the MuJoCo pool gives bitwise the same states on 1 and 2 threads", "[mujoco]") {
  engine::SceneSpec scene = test::task_scene("berkeley_humanoid", "soccer_ball");
  scene.joint_offset_range = 0.1;
  auto run = [&](int threads) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(threads));
    MujocoPool pool(scene, 8, 3);
    RowArrayXXf t = default_targets(pool);
    for (int k = 0; k < 20; ++k) {
      t.col(2) = 0.3f * std::sin(0.3f * float(k));  // a moving hip
      pool.step(t.data());
    }
    return RowArrayXXf(pool.state().joint_pos);
  };
  CHECK((run(1) == run(2)).all());
}

TEST_CASE("MuJoCo physics refuses what it does not model, by name", "[mujoco][bad_input]") {
  const engine::SceneSpec scene = test::task_scene("berkeley_humanoid", "soccer_ball");
  // A robot with no MJCF of its own (the bench holds one per shipped robot).
  engine::SceneSpec renamed = scene;
  auto robot = std::make_shared<engine::RobotModel>(*scene.robot);
  robot->name = "robot_without_mjcf";
  renamed.robot = robot;
  CHECK_THROWS_WITH(MujocoPool(renamed, 1, 1),
                    Contains("robot_without_mjcf.xml' does not exist") &&
                        Contains("robot 'robot_without_mjcf' has no MJCF model"));
  CHECK_THROWS_WITH(MujocoPool(scene, 1, 1, 0, "/nonexistent/robot.xml"),
                    Contains("'/nonexistent/robot.xml' does not exist"));
  // Another robot's MJCF: its joints are not this robot's.
  CHECK_THROWS_WITH(
      MujocoPool(scene, 1, 1, 0, engine_mujoco::robot_mjcf_path("unitree_h1")),
      Contains("unitree_h1.xml") && Contains("no body holds the robot's joint 'LL_HR'"));
  CHECK_THROWS_WITH(MujocoPool(test::task_scene("berkeley_humanoid", "box_0p5m", "slope"), 1, 1),
                    Contains("terrain 'slope' is not modelled in MuJoCo"));
  CHECK_THROWS_WITH(MujocoPool(scene, 0, 1), Contains("num_envs must be at least 1"));
  MujocoPool pool(scene, 1, 1);
  RowArrayXXf t = default_targets(pool);
  t(0, 3) = std::nanf("");
  CHECK_THROWS_WITH(pool.step(t.data()), Contains("non-finite joint target") && Contains("env 0") &&
                                             Contains(scene.robot->joint_names[3]));
  CHECK_THROWS_WITH(pool.save_state(), Contains("evaluation only"));
}

TEST_CASE("a soccer-kick env runs on MuJoCo physics and refuses to checkpoint it", "[mujoco]") {
  Config config = tasks::load_task_config("soccer-kick");
  config.set("robot=berkeley_humanoid");
  auto env = tasks::make_env(config, engine_mujoco::mujoco_pool_factory(), 2);
  env->reset(11);
  const auto& loco = dynamic_cast<const tasks::LocoManipulationEnv&>(*env);
  CHECK(loco.pool().physics_name() == "mujoco");
  CHECK_THROWS_WITH(loco.bullet_pool(), Contains("stepped by mujoco"));
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(env->spec().action_dim, 2);
  for (int k = 0; k < 5; ++k) env->step(zero);
  CHECK(env->batch().obs.allFinite());
  CHECK_THROWS_WITH(env->save_state(), Contains("evaluation only"));
  // Reach-avoid has no worlds to step.
  CHECK_THROWS_WITH(tasks::make_env(tasks::load_task_config("reach-avoid"),
                                    engine_mujoco::mujoco_pool_factory(), 2),
                    Contains("reach-avoid") && Contains("loco-manipulation tasks only"));
}

TEST_CASE("a ball at rest stays at rest in MuJoCo, and a dropped one bounces",
          "[mujoco][physics]") {
  engine::SceneSpec scene = test::task_scene("berkeley_humanoid", "soccer_ball");
  scene.decimation = 1;
  std::vector<ResetPlacement> at(2);
  at[0].position = Eigen::Vector3f(2.0f, 0.0f, 0.07f);  // resting on the ground
  at[1].position = Eigen::Vector3f(2.0f, 1.0f, 0.57f);  // 0.5 m above it
  MujocoPool mujoco(scene, 2, 1);
  mujoco.reset(EnvMask::Ones(2), at);
  const RowArrayXXf targets = default_targets(mujoco);
  float rest_max = 0, bounce_max = 0;
  bool bounced = false;
  for (int k = 0; k < 360; ++k) {  // 3 s
    mujoco.step(targets.data());
    const engine::PoolState& s = mujoco.state();
    rest_max = std::max(rest_max, s.object_pos(0, 2));
    bounced = bounced || s.object_lin_vel(1, 2) > 0;
    if (bounced) bounce_max = std::max(bounce_max, s.object_pos(1, 2));
  }
  // An underdamped soft contact near MuJoCo's stability limit once made a resting ball jump.
  CHECK(rest_max < 0.0705f);
  // Restitution 0.5 (the ball's 1 and the ground's 0, averaged as Bullet): a bounce to e^2 of
  // the drop, 0.125 m; MuJoCo's soft contact gives e = 0.45 (0.10 m), Bullet's 0.54 (0.14 m).
  const double e = std::sqrt((bounce_max - 0.07) / 0.5);
  CHECK(e > 0.35);
  CHECK(e < 0.6);
  CHECK(mujoco.state().object_pos(1, 2) == Approx(0.07).margin(0.002));  // at rest again
}

TEST_CASE("body damping acts alike in MuJoCo and Bullet", "[mujoco][physics]") {
  // G1 (the reference's body damping, 1/s linear and angular) without gravity, off the ground.
  engine::SceneSpec scene = test::task_scene("unitree_g1");
  scene.gravity = Eigen::Vector3d::Zero();
  scene.link_damping = true;
  const double d = scene.robot->link_linear_damping;
  REQUIRE(d == 1.0);
  const auto dt = scene.physics_dt;

  SECTION("a drifting robot slows as one body, at the closed form's rate") {
    // Every link moves at v and feels -d m v: v(n dt) = v0 (1 - d dt)^n, explicit as both step.
    const double v0 = 1.5;
    std::vector<ResetPlacement> at(1);
    at[0].base_velocity = Eigen::Vector3f(float(v0), 0, 0);
    engine::WorldPool bullet(scene, 1, 1);
    MujocoPool mujoco(scene, 1, 1);
    bullet.reset(EnvMask::Ones(1), at);
    mujoco.reset(EnvMask::Ones(1), at);
    const RowArrayXXf hold = default_targets(bullet);
    const int steps = 15;
    for (int k = 0; k < steps; ++k) {
      bullet.step(hold);
      mujoco.step(hold.data());
    }
    const double expected = v0 * std::pow(1 - d * dt, steps * scene.decimation);
    CHECK(bullet.state().base_lin_vel(0, 0) == Approx(expected).epsilon(2e-3));
    CHECK(mujoco.state().base_lin_vel(0, 0) == Approx(expected).epsilon(2e-3));
  }

  SECTION("a swinging leg loses the same speed to it in both engines") {
    // The joints driven 0.3 rad off the pose: links turn and move. What the damping changes in a
    // hip's speed after 0.2 s, in each engine, against the same run undamped.
    auto hip_speed = [&](auto&& make_pool, bool damped) {
      engine::SceneSpec s = scene;
      s.link_damping = damped;
      auto pool = make_pool(s);
      pool->reset(EnvMask::Ones(1), std::vector<ResetPlacement>(1));
      RowArrayXXf t = default_targets(*pool);
      t += 0.3f;
      for (int k = 0; k < 6; ++k) pool->step(t.data());
      return double(pool->state().joint_vel(0, 0));
    };
    const auto bullet = [](const engine::SceneSpec& s) {
      return std::make_unique<engine::WorldPool>(s, 1, 1);
    };
    const auto mujoco = [](const engine::SceneSpec& s) {
      return std::make_unique<MujocoPool>(s, 1, 1);
    };
    const double bullet_change = hip_speed(bullet, true) - hip_speed(bullet, false);
    const double mujoco_change = hip_speed(mujoco, true) - hip_speed(mujoco, false);
    INFO("hip speed change from the damping: Bullet "
         << bullet_change << ", MuJoCo " << mujoco_change << "; undamped "
         << hip_speed(bullet, false) << ", " << hip_speed(mujoco, false));
    // Measured: undamped -3.23 against -3.12 rad/s; the damping adds 0.34 and 0.28 rad/s (its
    // angular part alone 0.071 and 0.075). The swing is a PD transient, in which the two models'
    // small differences move the phase; a wrong frame or sign would change the sign or the size.
    CHECK(bullet_change > 0.1);
    CHECK(mujoco_change == Approx(bullet_change).epsilon(0.3));
  }
}
