// The loco-manipulation tasks on the Bullet pool: layout, rewards from the state, terminations,
// metrics, and configuration errors.
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"

#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "tasks/loco_manipulation/reward_terms.hpp"
#include "tasks/task_factory.hpp"

using namespace ogmp;
using tasks::LocoManipulationEnv;
using tasks::LocoManipulationSettings;
using Catch::Matchers::Contains;
using Rmd = oracle::ReachManipulateDetachOracle;

namespace {

LocoManipulationSettings settings(const std::string& task, const std::string& robot, int envs) {
  Config c = tasks::load_task_config(task);
  c.set("robot=" + robot);
  LocoManipulationSettings s = LocoManipulationSettings::from_config(c);
  s.num_envs = envs;
  s.random_initial_episode_length = false;
  return s;
}

Eigen::MatrixXf default_pose(const LocoManipulationEnv& env) {
  const auto& q0 = env.pool().robot().default_joint_pos;
  return q0.cast<float>().replicate(1, env.spec().num_envs);
}

}  // namespace

TEST_CASE("soccer-kick: observation layout and initial scene", "[loco]") {
  LocoManipulationEnv env(settings("soccer-kick", "berkeley_humanoid", 2));
  REQUIRE(env.spec().obs_dim == 41);  // 17 + 2 * 12, reference §4
  REQUIRE(env.spec().action_dim == 12);
  env.reset(3);
  const auto& o = env.batch().obs;
  CHECK(o(0, 0) == Approx(env.pool().robot().spawn_height).margin(0.02));  // base z
  CHECK(o(1, 0) == Approx(1.0f).margin(1e-3));                             // facing +x
  CHECK(o(11 + 24, 0) == Approx(1.0f).margin(0.05));                       // ball 1 m ahead
  CHECK(o(13 + 24, 0) == Approx(3.0f).margin(0.05));                       // target 3 m ahead
  CHECK(o(15 + 24, 0) == Approx(0.0f));                                    // phase 0: sin 0
  CHECK(o(16 + 24, 0) == Approx(1.0f));
  CHECK(env.oracle().automaton().mode()[0] == Rmd::kReach);
  CHECK(env.spec().max_episode_steps == 450);  // 15 s at 30 Hz
}

TEST_CASE("soccer-kick: every reward term matches the state it was computed from", "[loco][rewards]") {
  LocoManipulationEnv env(settings("soccer-kick", "berkeley_humanoid", 2));
  env.reset(3);
  env.step(default_pose(env));
  const auto& st = env.pool().state();
  const auto& b = env.batch();
  const Eigen::VectorXf ref = env.oracle().window().at(0, 1);  // phase 1 after one step
  const Eigen::Vector3f p = st.base_pos.row(0).transpose();
  using namespace tasks::rewards;
  CHECK(b.reward_terms(LocoManipulationEnv::kBasePosition, 0) == Approx(0.3f * base_position(p, ref.segment<3>(Rmd::kBasePos))));
  CHECK(b.reward_terms(LocoManipulationEnv::kBaseOrientation, 0) ==
        Approx(0.3f * base_orientation(st.base_quat.row(0).transpose(), ref.segment<4>(Rmd::kBaseQuat))));
  CHECK(b.reward_terms(LocoManipulationEnv::kBaseLinearVelocity, 0) ==
        Approx(0.15f * base_linear_velocity(st.base_lin_vel.row(0).transpose(), ref.segment<3>(Rmd::kBaseLinVel))));
  CHECK(b.reward_terms(LocoManipulationEnv::kBaseAngularVelocity, 0) ==
        Approx(0.15f * base_angular_velocity(st.base_ang_vel.row(0).transpose())));
  // The first step's torque rate is against zero torques.
  const Eigen::ArrayXf tau = st.joint_torque.row(0).transpose();
  CHECK(b.reward_terms(LocoManipulationEnv::kTorqueMagnitude, 0) == Approx(0.1f * torque_magnitude(tau, 100.0f)));
  CHECK(b.reward_terms(LocoManipulationEnv::kTorqueRate, 0) ==
        Approx(0.1f * torque_rate(tau, Eigen::ArrayXf::Zero(12), 100.0f)));
  CHECK(b.reward_terms(LocoManipulationEnv::kJointVelocity, 0) ==
        Approx(0.1f * joint_velocity(Eigen::ArrayXf(st.joint_vel.row(0).transpose()), 84.85f)));
  const Eigen::ArrayXf q0 = env.pool().robot().default_joint_pos.cast<float>().array();
  CHECK(b.reward_terms(LocoManipulationEnv::kDefaultJointPosition, 0) ==
        Approx(-0.1f * default_joint_deviation(Eigen::ArrayXf(st.joint_pos.row(0).transpose()), q0)));
  // In reach: no preference penalty, no object terms, and the ball at rest is not penalised.
  for (int t : {LocoManipulationEnv::kPreference, LocoManipulationEnv::kObjectProximity, LocoManipulationEnv::kObjectPosition,
                LocoManipulationEnv::kObjectVelocity, LocoManipulationEnv::kObjectRest}) {
    CHECK(b.reward_terms(t, 0) == 0.0f);
  }
  CHECK(b.reward[0] == Approx(b.reward_terms.col(0).sum()));
}

TEST_CASE("regularisation follows the robot's section (paper Table I)", "[loco][rewards]") {
  LocoManipulationEnv env(settings("soccer-stop", "hector_v1", 1));
  CHECK_FALSE(env.settings().regularize);
  env.reset(1);
  env.step(default_pose(env));
  for (int t : {LocoManipulationEnv::kTorqueMagnitude, LocoManipulationEnv::kTorqueRate, LocoManipulationEnv::kJointVelocity,
                LocoManipulationEnv::kDefaultJointPosition}) {
    CHECK(env.batch().reward_terms(t, 0) == 0.0f);
  }
}

TEST_CASE("rho bounds terminate in training only, falls always", "[loco][terminations]") {
  LocoManipulationSettings s = settings("soccer-kick", "berkeley_humanoid", 1);
  s.base_rho = Eigen::Vector3f(1e-4f, 1e-4f, 0.0f);  // so tight the first step leaves them
  {
    LocoManipulationEnv env(s);
    env.reset(1);
    env.step(default_pose(env));
    CHECK(env.batch().terminated[0] == 1);
    CHECK(env.batch().episode_metrics(LocoManipulationEnv::kRhoTerminated, 0) == 1.0f);
  }
  {
    LocoManipulationEnv env(s);
    env.set_evaluation(true);
    env.reset(1);
    env.step(default_pose(env));
    CHECK(env.batch().terminated[0] == 0);
    // Limp joints (all targets at the clamp's middle, 0 rad): the robot goes down and the
    // episode ends as a fall.
    Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(12, 1);
    int steps = 0;
    while (!env.batch().terminated[0] && steps++ < 300) env.step(zero);
    CHECK(env.batch().terminated[0] == 1);
    CHECK(env.batch().episode_metrics(LocoManipulationEnv::kFall, 0) == 1.0f);
    CHECK(env.batch().episode_metrics(LocoManipulationEnv::kSuccess, 0) == 0.0f);
  }
}

TEST_CASE("a non-finite action names the env", "[loco][bad_input]") {
  LocoManipulationEnv env(settings("move-box", "berkeley_humanoid", 3));
  env.reset(1);
  Eigen::MatrixXf a = default_pose(env);
  a(4, 2) = std::numeric_limits<float>::infinity();
  CHECK_THROWS_WITH(env.step(a), Contains("env 2"));
}

TEST_CASE("bad task configs are named", "[loco][bad_input]") {
  Config c = tasks::load_task_config("soccer-kick");
  c.set("robot=atlas");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(c),
                    Contains("no settings for robot 'atlas'") && Contains("berkeley_humanoid"));
  Config d = tasks::load_task_config("soccer-kick");
  d.set("robots.berkeley_humanoid.target_distance=-3.0");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(d), Contains("target_distance") && Contains("at least 0"));
  Config e = Config::from_string("task = \"soccer-kick\"\nrobot = \"berkeley_humanoid\"\n[robots.berkeley_humanoid]\n", "partial.toml");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(e), Contains("missing config key"));
  Config f = tasks::load_task_config("move-box");
  f.set("termination.base_rho=[0.4, 0.4]");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(f), Contains("termination.base_rho"));
}

TEST_CASE("every task and robot pair builds and steps", "[loco][integration]") {
  for (const std::string task : {"soccer-kick", "soccer-stop", "move-box", "move-box-slope"}) {
    for (const std::string robot : {"hector_v1", "berkeley_humanoid", "unitree_g1", "unitree_h1"}) {
      INFO(task << " / " << robot);
      LocoManipulationEnv env(settings(task, robot, 2));
      env.reset(5);
      CHECK(env.spec().obs_dim == 17 + 2 * env.spec().action_dim);
      for (int t = 0; t < 3; ++t) env.step(default_pose(env));
      CHECK(env.batch().obs.allFinite());
      CHECK(env.batch().reward.allFinite());
    }
  }
}

TEST_CASE("non-finite, overflowing and out-of-range task values are refused with the key", "[loco][bad_input]") {
  const auto refused = [](const std::string& assignment, const std::string& what) {
    Config c = tasks::load_task_config("soccer-kick");
    c.set(assignment);
    CHECK_THROWS_WITH(LocoManipulationSettings::from_config(c), Contains(what));
  };
  // 1e300 s overflowed the step count into 1-step episodes.
  refused("robots.berkeley_humanoid.episode_length_s=1e300",
          "'robots.berkeley_humanoid.episode_length_s' (from --set robots.berkeley_humanoid.episode_length_s=1e300) = "
          "1e+300 must be at most 3600");
  refused("termination.base_rho=[nan,nan,nan]", "'termination.base_rho'");
  refused("termination.base_rho=[nan,nan,nan]", "entry 1 = nan is not a finite number");
  refused("reward.base_position=inf", "'reward.base_position' (from --set reward.base_position=inf) = inf is not a finite number");
  refused("oracle.ranks=[0, 1, 4294967298]", "'oracle.ranks'");
  refused("oracle.ranks=[0, 1, 4294967298]", "entry 3 = 4294967298: entries must be at most 2147483647");
}
