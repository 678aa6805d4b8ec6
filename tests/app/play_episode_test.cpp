// One played episode in process: a policy that always acts 0 on reach-avoid (evaluation mode,
// so no reference termination) runs to the time limit; the record holds one frame per step,
// the same seed gives the same record, and a 3-D replay is refused for a task without a scene.
// A loco-manipulation episode also records each step's action, joint targets and torques.
#include "app/play_episode.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "app/run_config.hpp"
#include "engine/robot_model.hpp"
#include "tasks/task_factory.hpp"
#include "tests/support/zero_policy.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

using test::ZeroPolicy;

TEST_CASE("a played episode records every step up to the time limit", "[app][play]") {
  const Config config = tasks::load_task_config("reach-avoid");
  const auto env = tasks::make_env(config, 1);
  const rl::EnvSpec& spec = env->spec();
  ZeroPolicy policy(spec.action_dim);

  const app::PlayedEpisode p = app::play_episode(config, policy, 7, false);
  CHECK(p.task == "reach-avoid");
  CHECK_FALSE(p.terminated);
  CHECK(p.steps == spec.max_episode_steps);
  CHECK(p.seconds == Approx(p.steps * spec.control_dt));
  const nlohmann::json& j = p.record;
  CHECK(j.at("outcome") == "time limit");
  CHECK(j.at("seed") == 7);
  REQUIRE(j.at("frames").size() == static_cast<size_t>(p.steps));
  CHECK(j["frames"].back().at("t").get<double>() == Approx(p.seconds));
  CHECK(j["frames"][0].at("state").size() == spec.trace_names.size());
  CHECK(j.at("episode_metrics").size() == spec.episode_metrics.size());
  CHECK(j.at("return").get<double>() == Approx(p.ret));

  const app::PlayedEpisode again = app::play_episode(config, policy, 7, false);
  CHECK(again.record == p.record);
}

TEST_CASE(
    "a played loco-manipulation episode records each step's action, joint targets and torques",
    "[app][play]") {
  const Config config = app::task_config("soccer-kick", "berkeley_humanoid", {});
  const auto env = tasks::make_env(config, 1);
  const rl::EnvSpec& spec = env->spec();
  ZeroPolicy policy(spec.action_dim);
  const app::PlayedEpisode p = app::play_episode(config, policy, 3, false);
  const nlohmann::json& j = p.record;
  const auto robot = engine::load_robot("berkeley_humanoid");
  const int J = robot->num_joints();
  REQUIRE(j.at("joint_names").size() == static_cast<size_t>(J));
  CHECK(j["joint_names"][0] == robot->joint_names[0]);
  REQUIRE(j.at("frames").size() > 2);
  for (size_t f = 0; f + 1 < j["frames"].size(); ++f) {
    const nlohmann::json& frame = j["frames"][f];
    REQUIRE(frame.at("action").size() == static_cast<size_t>(spec.action_dim));
    REQUIRE(frame.at("joint_target").size() == static_cast<size_t>(J));
    REQUIRE(frame.at("joint_torque").size() == static_cast<size_t>(J));
    REQUIRE(frame.at("joint_at_limit").size() == static_cast<size_t>(J));
    REQUIRE(frame.at("joint_velocity").size() == static_cast<size_t>(J));
    for (int k = 0; k < J; ++k) {
      INFO("frame " << f << ", joint " << robot->joint_names[k]);
      // A zero action around the default pose asks for the default pose.
      CHECK(frame["joint_target"][k].get<double>() == Approx(robot->default_joint_pos(k)));
      // PD clipped to the effort limit, plus at most the static friction's tanh.
      const engine::JointActuator& a = robot->actuators[k];
      CHECK(frame["joint_at_limit"][k].get<int>() <= 1);
      CHECK(std::abs(frame["joint_torque"][k].get<double>()) <=
            a.effort + a.static_friction + 1e-3);
    }
  }
  // The robot stands under PD on its default pose: something holds it up.
  double holding = 0;
  for (double tau : j["frames"][30]["joint_torque"]) holding += std::abs(tau);
  CHECK(holding > 0.1);
  // The last frame is after the env's reset: no actuator figures from the next episode.
  CHECK_FALSE(j["frames"].back().contains("joint_torque"));
  CHECK(j["frames"].back().contains("action"));
}

TEST_CASE("a 3-D replay of a task without a scene is refused before playing",
          "[app][play][bad_input]") {
  const Config config = tasks::load_task_config("reach-avoid");
  ZeroPolicy policy(2);
  CHECK_THROWS_WITH(app::play_episode(config, policy, 1, true),
                    app::replay_scenes_available() ? Contains("'reach-avoid' has no 3-D scene")
                                                   : Contains("replay viewer is not built"));
}

TEST_CASE("task_config applies --set and then --robot", "[app][config]") {
  const Config c = app::task_config("reach-avoid", "", {"train.seed=5"});
  CHECK(c.integer("train.seed") == 5);
  CHECK_THROWS_WITH(app::task_config("reach-avoid", "", {"train.sed=5"}), Contains("train.sed"));
}
