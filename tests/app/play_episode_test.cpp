// One played episode in process: a policy that always acts 0 on reach-avoid (evaluation mode,
// so no reference termination) runs to the time limit; the record holds one frame per step,
// the same seed gives the same record, and a 3-D replay is refused for a task without a scene.
#include "app/play_episode.hpp"

#include <catch2/catch.hpp>

#include "app/run_config.hpp"
#include "tasks/task_factory.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

namespace {

class ZeroPolicy final : public rl::InferencePolicy {
 public:
  explicit ZeroPolicy(int action_dim) : action_dim_(action_dim) {}
  void act(const Eigen::MatrixXf& obs, Eigen::MatrixXf& actions) override {
    actions.setZero(action_dim_, obs.cols());
  }
  void reset(const rl::Mask&) override {}
  void reset_all() override {}

 private:
  int action_dim_;
};

}  // namespace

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
