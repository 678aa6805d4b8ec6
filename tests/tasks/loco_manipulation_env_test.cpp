// The loco-manipulation tasks on the Bullet pool: layout, rewards from the state, terminations,
// metrics, and configuration errors.
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"

#include <catch2/catch.hpp>
#include <memory>

#include "common/error.hpp"
#include "tasks/loco_manipulation/reward_terms.hpp"
#include "tasks/loco_manipulation/single_mode.hpp"
#include "tasks/task_factory.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
using tasks::LocoManipulationEnv;
using tasks::LocoManipulationSettings;
using Rmd = oracle::ReachManipulateDetachOracle;

namespace {

int term(const char* name) {
  return tasks::term_index(tasks::loco_manipulation::kRewardTerms, name);
}
int metric(const char* name) {
  return tasks::term_index(tasks::loco_manipulation::kEpisodeMetrics, name);
}

LocoManipulationSettings settings(const std::string& task, const std::string& robot, int envs) {
  Config c = tasks::load_task_config(task);
  c.set("robot=" + robot);
  LocoManipulationSettings s = LocoManipulationSettings::from_config(c);
  s.num_envs = envs;
  s.random_initial_episode_length = false;
  // These tests speak in absolute joint targets (the task default is targets around the pose).
  s.action_offset_default = false;
  s.action_scale = 1.0f;
  return s;
}

Eigen::MatrixXf default_pose(const LocoManipulationEnv& env) {
  const auto& q0 = env.pool().robot().default_joint_pos;
  return q0.cast<float>().replicate(1, env.spec().num_envs);
}

}  // namespace

TEST_CASE("soccer-kick: observation layout and initial scene", "[loco]") {
  LocoManipulationEnv env(settings("soccer-kick", "berkeley_humanoid", 2));
  REQUIRE(env.spec().obs_dim == 41);  // 17 + 2 * 12 (docs/reference-settings.md)
  REQUIRE(env.spec().action_dim == 12);
  env.reset(3);
  const auto& o = env.batch().obs;
  const auto at = [&](const std::string& segment) {
    for (const auto& r : env.spec().observation_segments) {
      if (r.name == segment) return r.offset;
    }
    FAIL("no observation segment " << segment);
    return -1;
  };
  CHECK(o(at("base_z"), 0) == Approx(env.pool().robot().spawn_height).margin(0.02));
  CHECK(o(at("base_quat"), 0) == Approx(1.0f).margin(1e-3));           // facing +x
  CHECK(o(at("object_relative_xy"), 0) == Approx(1.0f).margin(0.05));  // ball 1 m ahead
  CHECK(o(at("target_relative_xy"), 0) == Approx(3.0f).margin(0.05));  // target 3 m ahead
  CHECK(o(at("phase"), 0) == Approx(0.0f));                            // phase 0: sin 0
  CHECK(o(at("phase") + 1, 0) == Approx(1.0f));
  CHECK(env.oracle().automaton().mode()[0] == Rmd::kReach);
  CHECK(env.spec().max_episode_steps == 450);  // 15 s at 30 Hz
}

TEST_CASE("soccer-kick: every reward term matches the state it was computed from",
          "[loco][rewards]") {
  LocoManipulationEnv env(settings("soccer-kick", "berkeley_humanoid", 2));
  env.reset(3);
  env.step(default_pose(env));
  const auto& st = env.pool().state();
  const auto& b = env.batch();
  const Eigen::VectorXf ref = env.oracle().window().at(0, 1);  // phase 1 after one step
  const Eigen::Vector3f p = st.base_pos.row(0).transpose();
  using namespace tasks::rewards;
  CHECK(b.reward_terms(term("base_position"), 0) ==
        Approx(0.3f * base_position(p, ref.segment<3>(Rmd::kBasePos))));
  CHECK(b.reward_terms(term("base_orientation"), 0) ==
        Approx(0.3f *
               base_orientation(st.base_quat.row(0).transpose(), ref.segment<4>(Rmd::kBaseQuat))));
  CHECK(b.reward_terms(term("base_linear_velocity"), 0) ==
        Approx(0.15f * base_linear_velocity(st.base_lin_vel.row(0).transpose(),
                                            ref.segment<3>(Rmd::kBaseLinVel))));
  CHECK(b.reward_terms(term("base_angular_velocity"), 0) ==
        Approx(0.15f * base_angular_velocity(st.base_ang_vel.row(0).transpose())));
  // The first step's torque rate is against zero torques.
  const Eigen::ArrayXf tau = st.joint_torque.row(0).transpose();
  CHECK(b.reward_terms(term("torque_magnitude"), 0) ==
        Approx(0.1f * torque_magnitude(tau, 100.0f)));
  CHECK(b.reward_terms(term("torque_rate"), 0) ==
        Approx(0.1f * torque_rate(tau, Eigen::ArrayXf::Zero(12), 100.0f)));
  CHECK(b.reward_terms(term("joint_velocity"), 0) ==
        Approx(0.1f * joint_velocity(Eigen::ArrayXf(st.joint_vel.row(0).transpose()), 84.85f)));
  const Eigen::ArrayXf q0 = env.pool().robot().default_joint_pos.cast<float>().array();
  CHECK(
      b.reward_terms(term("default_joint_position"), 0) ==
      Approx(-0.1f * default_joint_deviation(Eigen::ArrayXf(st.joint_pos.row(0).transpose()), q0)));
  // In reach: no preference penalty, no object terms, and the ball at rest is not penalised.
  for (const int t : {term("preference"), term("object_proximity"), term("object_position"),
                      term("object_velocity"), term("object_rest")}) {
    CHECK(b.reward_terms(t, 0) == 0.0f);
  }
  CHECK(b.reward[0] == Approx(b.reward_terms.col(0).sum()));
}

TEST_CASE("regularisation follows the robot's section (paper Table I)", "[loco][rewards]") {
  LocoManipulationEnv env(settings("soccer-stop", "hector_v1", 1));
  CHECK_FALSE(env.settings().regularize);
  env.reset(1);
  env.step(default_pose(env));
  for (const int t : {term("torque_magnitude"), term("torque_rate"), term("joint_velocity"),
                      term("default_joint_position")}) {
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
    CHECK(env.batch().episode_metrics(metric("rho_terminated"), 0) == 1.0f);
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
    CHECK(env.batch().episode_metrics(metric("fall"), 0) == 1.0f);
    CHECK(env.batch().episode_metrics(metric("success"), 0) == 0.0f);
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
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(d),
                    Contains("target_distance") && Contains("at least 0"));
  Config e = Config::from_string(
      "task = \"soccer-kick\"\nrobot = \"berkeley_humanoid\"\n[robots.berkeley_humanoid]\n",
      "partial.toml");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(e), Contains("missing config key"));
  Config f = tasks::load_task_config("move-box");
  f.set("termination.base_rho=[0.4, 0.4]");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(f), Contains("termination.base_rho"));
  Config g = tasks::load_task_config("soccer-kick");
  g.set("env.contact_solver=mujoco");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(g),
                    Contains("env.contact_solver") && Contains("ogmp"));
}

TEST_CASE("env.contact_solver reaches the pool's scene, and ogmp's is the default", "[loco]") {
  Config c = tasks::load_task_config("soccer-kick");
  CHECK(LocoManipulationSettings::from_config(c).contact_solver ==
        engine::ContactSolverKind::kShared);
  for (const auto& [name, kind] : {std::pair{"bullet", engine::ContactSolverKind::kBullet},
                                   std::pair{"ogmp", engine::ContactSolverKind::kShared}}) {
    c.set(std::string("env.contact_solver=") + name);
    LocoManipulationSettings s = LocoManipulationSettings::from_config(c);
    REQUIRE(s.contact_solver == kind);
    s.num_envs = 2;
    LocoManipulationEnv env(s);
    env.reset(1);
    CHECK(env.pool().scene().contact_solver == kind);
  }
}

TEST_CASE("env.solver_iterations and env.contact_reduction reach the scene, off by default",
          "[loco]") {
  Config c = tasks::load_task_config("soccer-kick");
  LocoManipulationSettings d = LocoManipulationSettings::from_config(c);
  CHECK(d.solver_iterations == 10);
  CHECK_FALSE(d.shared_solver.reduction);
  c.set("env.contact_solver=bullet");
  c.set("env.contact_reduction=true");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(c),
                    Contains("env.contact_reduction") && Contains("ogmp"));
  c.set("env.contact_solver=ogmp");
  c.set("env.solver_iterations=7");
  LocoManipulationSettings s = LocoManipulationSettings::from_config(c);
  s.num_envs = 2;
  LocoManipulationEnv env(s);
  env.reset(1);
  CHECK(env.pool().scene().solver_iterations == 7);
  CHECK(env.pool().scene().shared_solver.reduction);
  c.set("env.solver_iterations=0");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(c), Contains("env.solver_iterations"));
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

TEST_CASE("the default action holds the default pose: targets = pose + 0.5 a", "[loco]") {
  Config c = tasks::load_task_config("soccer-kick");
  LocoManipulationSettings s = LocoManipulationSettings::from_config(c);
  s.num_envs = 1;
  REQUIRE(s.action_offset_default);
  REQUIRE(s.action_scale == 0.5f);
  LocoManipulationEnv env(s);
  env.reset(2);
  for (int t = 0; t < 30; ++t) env.step(Eigen::MatrixXf::Zero(env.spec().action_dim, 1));
  const Eigen::ArrayXf q = env.pool().state().joint_pos.row(0).transpose();
  const Eigen::ArrayXf q0 = env.pool().robot().default_joint_pos.cast<float>().array();
  CHECK((q - q0).abs().maxCoeff() < 0.1f);
  CHECK(env.batch().terminated[0] == 0);
}

TEST_CASE("multi-policy baseline: each mode's training starts its episodes in that mode",
          "[loco][multi_policy]") {
  for (const int mode : {Rmd::kReach, Rmd::kManipulate, Rmd::kDetach}) {
    INFO("mode " << mode);
    LocoManipulationSettings s = settings("soccer-kick", "berkeley_humanoid", 8);
    s.single_mode = mode;
    s.single_mode_joint_offset = 0.1;
    s.single_mode_position_offset = 0.05f;
    s.single_mode_yaw_offset = 0.26f;
    s.single_mode_base_speed = Eigen::Vector2f(0.5f, 1.0f);
    s.single_mode_detach_base_speed = Eigen::Vector2f::Zero();  // its moving start: below
    LocoManipulationEnv env(s);
    env.reset(4);
    const auto& st = env.pool().state();
    const Eigen::ArrayXf q0 = env.pool().robot().default_joint_pos.cast<float>().array();
    float max_offset = 0, min_speed = 1e9f, max_speed = 0;
    for (int e = 0; e < 8; ++e) {
      CHECK(env.oracle().automaton().mode()[e] == mode);
      CHECK(env.batch().mode[e] == mode);
      const Eigen::Vector2f robot = st.base_pos.row(e).head<2>().transpose();
      const Eigen::Vector2f ball = st.object_pos.row(e).head<2>().transpose();
      const float to_ball = (ball - robot).norm();
      // Manipulate starts moving toward the target, as reach hands over; the others at rest.
      const Eigen::Vector3f v = st.base_lin_vel.row(e).transpose();
      CHECK(v.z() == 0.0f);
      CHECK(st.joint_vel.row(e).isZero());
      CHECK(st.object_lin_vel.row(e).isZero());
      min_speed = std::min(min_speed, v.norm());
      max_speed = std::max(max_speed, v.norm());
      if (mode == Rmd::kManipulate) {
        const Eigen::Vector2f to_target = env.target().col(e) - robot;
        CHECK(v.head<2>().normalized().dot(to_target.normalized()) == Approx(1.0f).margin(1e-5));
      }
      if (mode == Rmd::kReach) {
        CHECK(to_ball == Approx(1.0f).margin(0.01));  // the whole task's start
      } else {
        CHECK(to_ball < s.oracle.reach_threshold);
        CHECK(to_ball > 0.2f);
      }
      max_offset = std::max(
          max_offset, (Eigen::ArrayXf(st.joint_pos.row(e).transpose()) - q0).abs().maxCoeff());
    }
    // The manipulate and kick policies start from randomised joints, reach from the pose.
    if (mode == Rmd::kReach)
      CHECK(max_offset < 1e-3f);
    else
      CHECK((max_offset > 0.02f && max_offset <= 0.1001f));
    if (mode == Rmd::kManipulate) {  // U(0.5, 1) x the reference speed, and not all the same
      CHECK(min_speed >= 0.5f * s.oracle.speed * 0.9999f);
      CHECK(max_speed <= 1.0f * s.oracle.speed * 1.0001f);
      CHECK(max_speed - min_speed > 0.05f * s.oracle.speed);
    } else {
      CHECK(max_speed == 0.0f);
    }
  }
}

TEST_CASE("termination.base_rho_detach bounds the base in detach only, base_rho elsewhere",
          "[loco][terminations]") {
  // Bounds so tight that the first step leaves them, in x and y; z unchecked.
  const Eigen::Vector3f tight(1e-4f, 1e-4f, 0.0f), off = Eigen::Vector3f::Zero();
  auto first_step_ends = [&](int start_mode, const Eigen::Vector3f& base,
                             const Eigen::Vector3f& detach) {
    LocoManipulationSettings s = settings("soccer-kick", "berkeley_humanoid", 1);
    s.base_rho = base;
    s.base_rho_detach = detach;
    if (start_mode == Rmd::kDetach) {
      s.single_mode = Rmd::kDetach;  // the episode starts in detach, on the target
      s.single_mode_position_offset = 0.05f;
    }
    LocoManipulationEnv env(s);
    env.reset(1);
    REQUIRE(env.oracle().automaton().mode()[0] == start_mode);
    env.step(default_pose(env));
    REQUIRE(env.oracle().automaton().mode()[0] == start_mode);
    return env.batch().terminated[0] == 1;
  };
  CHECK(first_step_ends(Rmd::kReach, tight, off));        // reach: base_rho
  CHECK_FALSE(first_step_ends(Rmd::kReach, off, tight));  // ... not the detach bounds
  CHECK(first_step_ends(Rmd::kDetach, off, tight));       // detach: its own
  CHECK_FALSE(first_step_ends(Rmd::kDetach, tight, off));

  // Unset (the task default, []) it is base_rho's, as in the reference implementation.
  Config c = tasks::load_task_config("soccer-kick");
  CHECK(c.reals("termination.base_rho_detach").empty());
  const LocoManipulationSettings same = LocoManipulationSettings::from_config(c);
  CHECK(same.base_rho_detach == same.base_rho);
  c.set("termination.base_rho_detach=[0.0, 0.0, 0.2]");
  CHECK(LocoManipulationSettings::from_config(c).base_rho_detach == Eigen::Vector3f(0, 0, 0.2f));
  c.set("termination.base_rho_detach=[0.4, 0.4]");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(c),
                    Contains("termination.base_rho_detach") && Contains("3 bounds"));
}

TEST_CASE("multi-policy baseline: detach can start arriving on the target, without new draws",
          "[loco][multi_policy]") {
  auto start = [](Eigen::Vector2f speed) {
    LocoManipulationSettings s = settings("soccer-kick", "berkeley_humanoid", 6);
    s.single_mode = Rmd::kDetach;
    s.single_mode_position_offset = 0.05f;
    s.single_mode_yaw_offset = 0.26f;
    s.single_mode_detach_base_speed = speed;
    auto env = std::make_unique<LocoManipulationEnv>(s);
    env->reset(3);
    return env;
  };
  const auto rest = start(Eigen::Vector2f(0, 0));
  const auto fixed = start(Eigen::Vector2f(0.8f, 0.8f));
  const auto spread = start(Eigen::Vector2f(0.5f, 1.0f));
  const float speed = settings("soccer-kick", "berkeley_humanoid", 1).oracle.speed;
  for (int e = 0; e < 6; ++e) {
    INFO("env " << e);
    CHECK(rest->pool().state().base_lin_vel.row(e).isZero());
    // One speed draws nothing: the same ball and target as at rest, the base moving along the
    // task heading (the ball lies ahead along it).
    CHECK(
        (fixed->pool().state().object_pos.row(e) == rest->pool().state().object_pos.row(e)).all());
    CHECK(fixed->target().col(e) == rest->target().col(e));
    const Eigen::Vector3f v = fixed->pool().state().base_lin_vel.row(e).transpose();
    CHECK(v.norm() == Approx(0.8f * speed).epsilon(1e-5));
    const Eigen::Vector2f ball = fixed->pool().state().object_pos.row(e).head<2>().transpose() -
                                 fixed->pool().state().base_pos.row(e).head<2>().transpose();
    CHECK(v.head<2>().normalized().dot(ball.normalized()) > 0.9f);
    const float drawn = spread->pool().state().base_lin_vel.row(e).matrix().norm();
    CHECK((drawn >= 0.5f * speed * 0.9999f && drawn <= speed * 1.0001f));
    CHECK(spread->oracle().automaton().mode()[e] == Rmd::kDetach);
  }
}

TEST_CASE("multi-policy baseline: a moving manipulate start keeps up with its reference",
          "[loco][multi_policy]") {
  // The robot holding its pose from a start at the reference speed stays within the x bound for
  // longer than from rest (the first manipulate training ended at step 15 behind the reference).
  auto steps_within_bounds = [](float speed) {
    LocoManipulationSettings s = settings("soccer-kick", "berkeley_humanoid", 4);
    s.single_mode = Rmd::kManipulate;
    s.single_mode_base_speed = Eigen::Vector2f(speed, speed);
    LocoManipulationEnv env(s);
    env.reset(9);
    const Eigen::MatrixXf hold = default_pose(env);
    for (int k = 1; k <= 60; ++k) {
      env.step(hold);
      if (env.batch().terminated.any()) return k;
    }
    return 61;
  };
  const int from_rest = steps_within_bounds(0.0f);
  const int moving = steps_within_bounds(1.0f);
  INFO("from rest " << from_rest << " steps, moving " << moving);
  CHECK(moving > from_rest);
}

TEST_CASE("each ended episode names its cause, and eval.rho_terminations keeps the bounds on",
          "[loco][terminations]") {
  namespace lm = tasks::loco_manipulation;
  const auto cause = [](const LocoManipulationEnv& env, int e) {
    return env.spec().end_causes.at(static_cast<size_t>(env.batch().end_cause[e]));
  };
  // Each axis and side has its own name.
  const auto name = [](int axis, bool beyond) {
    return std::string(lm::kEndCauseNames.at(static_cast<size_t>(lm::rho_end_cause(axis, beyond))));
  };
  CHECK(name(0, true) == "rho base x+");
  CHECK(name(0, false) == "rho base x-");
  CHECK(name(2, false) == "rho base z-");
  CHECK(name(3, true) == "rho object x+");
  CHECK(name(4, false) == "rho object y-");
  CHECK(lm::kEndCauseNames[lm::kEndLeftMode] == "left its mode");
  LocoManipulationSettings s = settings("soccer-kick", "berkeley_humanoid", 3);
  REQUIRE(s.eval_rho_terminations == false);  // the task default: evaluations run without them
  // Only one axis checked at a time, each far tighter than one step's drift: the name says which
  // axis and on which side of the reference the base was. At rest at the start the reference
  // leads the base along +x (it runs towards the ball), and the base, spawned above its nominal
  // height, is above the z reference.
  for (const auto& [rho, expected] :
       {std::pair{Eigen::Vector3f(1e-5f, 0.0f, 0.0f), "rho base x-"},
        std::pair{Eigen::Vector3f(0.0f, 0.0f, 1e-5f), "rho base z+"}}) {
    s.base_rho = rho;
    s.eval_rho_terminations = true;
    LocoManipulationEnv env(s);
    REQUIRE(env.spec().end_causes.size() == lm::kEndCauseNames.size());
    env.set_evaluation(true);  // evaluation mode, yet the bounds stay on
    env.reset(2);
    env.step(default_pose(env));
    for (int e = 0; e < 3; ++e) {
      REQUIRE(env.batch().terminated[e] == 1);
      CHECK(cause(env, e) == expected);
      CHECK(env.batch().episode_metrics(metric("rho_terminated"), e) == 1.0f);
    }
  }
  // Without eval.rho_terminations the same bound leaves evaluations alone; limp joints end
  // every episode as a fall, and the time limit ends the ones that stand.
  s.base_rho = Eigen::Vector3f(1e-5f, 1e-5f, 1e-5f);
  s.eval_rho_terminations = false;
  s.max_episode_steps = 5;
  LocoManipulationEnv env(s);
  env.set_evaluation(true);
  env.reset(2);
  for (int k = 0; k < 4; ++k) {
    env.step(default_pose(env));
    REQUIRE_FALSE(env.batch().terminated.any());
  }
  env.step(default_pose(env));
  for (int e = 0; e < 3; ++e) {
    REQUIRE(env.batch().truncated[e] == 1);
    CHECK(cause(env, e) == "time limit");
  }
  s.max_episode_steps = 1000;
  LocoManipulationEnv limp(s);
  limp.set_evaluation(true);
  limp.reset(2);
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(12, 3);
  int steps = 0;
  while (!limp.batch().terminated[0] && steps++ < 300) limp.step(zero);
  REQUIRE(limp.batch().terminated[0] == 1);
  CHECK(cause(limp, 0) == "fall");
}

TEST_CASE("multi-policy baseline: leaving the mode hands over upwards and fails downwards",
          "[loco][multi_policy]") {
  using tasks::single_mode_end;
  using tasks::SingleModeEnd;
  const int ranks[3] = {0, 1, 2};
  CHECK(single_mode_end(Rmd::kReach, ranks, Rmd::kReach, Rmd::kReach) == SingleModeEnd::kStays);
  CHECK(single_mode_end(Rmd::kReach, ranks, Rmd::kReach, Rmd::kManipulate) ==
        SingleModeEnd::kHandoff);
  CHECK(single_mode_end(Rmd::kManipulate, ranks, Rmd::kManipulate, Rmd::kDetach) ==
        SingleModeEnd::kHandoff);
  CHECK(single_mode_end(Rmd::kManipulate, ranks, Rmd::kManipulate, Rmd::kReach) ==
        SingleModeEnd::kFailed);
  CHECK(single_mode_end(Rmd::kDetach, ranks, Rmd::kDetach, Rmd::kManipulate) ==
        SingleModeEnd::kFailed);
  // Ranks decide, not mode numbers: with reach ranked above manipulate, that drop is a handoff.
  const int swapped[3] = {1, 0, 2};
  CHECK(single_mode_end(Rmd::kManipulate, swapped, Rmd::kManipulate, Rmd::kReach) ==
        SingleModeEnd::kHandoff);
}

TEST_CASE("multi-policy baseline: a bad single mode is named", "[loco][multi_policy][bad_input]") {
  Config c = tasks::load_task_config("soccer-kick");
  c.set("env.single_mode=kick");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(c),
                    Contains("env.single_mode") && Contains("kick"));
  Config d = tasks::load_task_config("soccer-kick");
  d.set("env.single_mode_base_offset=[0.05]");
  CHECK_THROWS_WITH(LocoManipulationSettings::from_config(d),
                    Contains("env.single_mode_base_offset"));
  for (const char* key : {"env.single_mode_base_speed", "env.single_mode_detach_base_speed"}) {
    for (const char* bad : {"[0.5]", "[1.0, 0.5]", "[-0.1, 1.0]", "[0.5, 3.0]", "[nan, 1.0]"}) {
      Config v = tasks::load_task_config("soccer-kick");
      v.set(std::string(key) + "=" + bad);
      INFO(key << " = " << bad);
      CHECK_THROWS_WITH(LocoManipulationSettings::from_config(v), Contains(key));
    }
  }
}

TEST_CASE("loco-manipulation tables: names, sizes, kinds and the spec that follows",
          "[loco][tables]") {
  namespace lm = tasks::loco_manipulation;
  CHECK(tasks::term_names(lm::kRewardTerms) ==
        std::vector<std::string>{
            "base_position", "base_orientation", "base_linear_velocity", "base_angular_velocity",
            "torque_magnitude", "torque_rate", "joint_velocity", "default_joint_position",
            "preference", "object_proximity", "object_position", "object_velocity", "object_rest"});
  CHECK(tasks::term_names(lm::kEpisodeMetrics) ==
        std::vector<std::string>{"success", "fall", "contacts", "reached_detach", "rho_terminated",
                                 "unstable"});
  CHECK(tasks::metric_kinds(lm::kEpisodeMetrics) ==
        std::vector<rl::MetricKind>{rl::MetricKind::kSuccess, rl::MetricKind::kRate,
                                    rl::MetricKind::kCount, rl::MetricKind::kRate,
                                    rl::MetricKind::kRate, rl::MetricKind::kRate});
  // Reference §4 for a 12-joint robot: 17 + 2 * 12 entries.
  const auto layout = tasks::observation_layout(lm::kObservationSegments, 12);
  std::vector<std::pair<int, int>> ranges;
  for (const auto& r : layout) ranges.emplace_back(r.offset, r.size);
  CHECK(ranges ==
        std::vector<std::pair<int, int>>{
            {0, 1}, {1, 4}, {5, 12}, {17, 3}, {20, 3}, {23, 12}, {35, 2}, {37, 2}, {39, 2}});
  CHECK(tasks::observation_size(lm::kObservationSegments, 10) == 37);
  // The regularisation terms are the four the robot's `regularize` switches.
  int regularisation = 0;
  for (const auto& t : lm::kRewardTerms) regularisation += t.regularisation ? 1 : 0;
  CHECK(regularisation == 4);

  for (const std::string task : {"soccer-kick", "soccer-stop", "move-box", "move-box-slope"}) {
    INFO(task);
    const Config c = tasks::load_task_config(task);
    for (const auto& t : lm::kRewardTerms) CHECK(c.has(t.weight_key));
  }
  LocoManipulationEnv env(settings("soccer-kick", "berkeley_humanoid", 2));
  const rl::EnvSpec& spec = env.spec();
  CHECK(spec.reward_terms == tasks::term_names(lm::kRewardTerms));
  CHECK(spec.episode_metrics == tasks::term_names(lm::kEpisodeMetrics));
  CHECK(spec.episode_metric_kinds == tasks::metric_kinds(lm::kEpisodeMetrics));
  CHECK(spec.obs_dim == tasks::observation_size(spec.observation_segments));
  CHECK(spec.observation_segments.size() == lm::kObservationSegments.size());
  CHECK(env.settings().weights[static_cast<size_t>(term("preference"))] == -5.0f);
}

TEST_CASE("regularisation weights are zero where the robot is not regularised",
          "[loco][tables][config]") {
  const LocoManipulationSettings hector = settings("soccer-stop", "hector_v1", 1);
  const LocoManipulationSettings berkeley = settings("soccer-stop", "berkeley_humanoid", 1);
  for (size_t k = 0; k < tasks::loco_manipulation::kRewardTerms.size(); ++k) {
    INFO(tasks::loco_manipulation::kRewardTerms[k].name);
    if (tasks::loco_manipulation::kRewardTerms[k].regularisation) {
      CHECK(hector.weights[k] == 0.0f);
      CHECK(berkeley.weights[k] != 0.0f);
    } else {
      CHECK(hector.weights[k] == berkeley.weights[k]);
    }
  }
}

TEST_CASE("non-finite, overflowing and out-of-range task values are refused with the key",
          "[loco][bad_input]") {
  const auto refused = [](const std::string& assignment, const std::string& what) {
    Config c = tasks::load_task_config("soccer-kick");
    c.set(assignment);
    CHECK_THROWS_WITH(LocoManipulationSettings::from_config(c), Contains(what));
  };
  // 1e300 s overflowed the step count into 1-step episodes.
  refused("robots.berkeley_humanoid.episode_length_s=1e300",
          "'robots.berkeley_humanoid.episode_length_s' (from --set "
          "robots.berkeley_humanoid.episode_length_s=1e300) = "
          "1e+300 must be at most 3600");
  refused("termination.base_rho=[nan,nan,nan]", "'termination.base_rho'");
  refused("termination.base_rho=[nan,nan,nan]", "entry 1 = nan is not a finite number");
  refused(
      "reward.base_position=inf",
      "'reward.base_position' (from --set reward.base_position=inf) = inf is not a finite number");
  refused("oracle.ranks=[0, 1, 4294967298]", "'oracle.ranks'");
  refused("oracle.ranks=[0, 1, 4294967298]", "entry 3 = 4294967298: entries must be at most 1000");
  refused("oracle.ranks=[-1, 1, 2]", "'oracle.ranks'");
  // Values a float cannot hold became inf.
  refused("reward.object_position=1e300", "'reward.object_position'");
  refused("reward.object_position=1e300", "must be at most 1e+06");
  refused("env.heading_range_deg=[0, 1e300]", "'env.heading_range_deg'");
  refused("termination.base_rho=[0.4, 0.4, 1e300]", "'termination.base_rho'");
}
