#include "app/play_episode.hpp"

#include <vector>

#include "common/error.hpp"
#include "engine/physics_pool.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"
#ifdef OGMP_HAVE_VIEWER
#include "viewer/replay_recording.hpp"
#endif

namespace ogmp::app {
namespace {

template <typename Column>
std::vector<typename Column::Scalar> values(const Column& c) {
  return std::vector<typename Column::Scalar>(c.data(), c.data() + c.size());
}

}  // namespace

bool replay_scenes_available() {
#ifdef OGMP_HAVE_VIEWER
  return true;
#else
  return false;
#endif
}

PlayedEpisode play_episode(const Config& config, rl::InferencePolicy& policy, long long seed,
                           bool need_scene) {
  if (need_scene && !replay_scenes_available())
    throw Error("the replay viewer is not built here (it needs zlib: tools/bootstrap.sh)");
  auto env = tasks::make_env(config, 1);
  const rl::EnvSpec& spec = env->spec();
  env->set_evaluation(true);
  env->reset(static_cast<uint64_t>(seed));
  policy.check_env(spec, config.string("task"));
  policy.reset_all();

  // The 3-D replay: the scene once, then every step's body poses as the engine left them.
  nlohmann::json replay;
  const auto* loco = dynamic_cast<const tasks::LocoManipulationEnv*>(env.get());
#ifdef OGMP_HAVE_VIEWER
  if (loco) {
    replay["format"] = viewer::kReplayFormat;
    replay["format_version"] = viewer::kReplayFormatVersion;
    replay["geometry"] = viewer::scene_json(loco->bullet_pool());
    replay["target"] =
        viewer::target_json(loco->target().col(0), loco->settings().success.detach_threshold);
    nlohmann::json initial = viewer::frame_poses(loco->bullet_pool(), 0);
    initial["t"] = 0.0;
    initial["mode"] = env->batch().mode_to[0];
    replay["initial"] = initial;
  }
  const bool has_scene = loco != nullptr;
#else
  const bool has_scene = false;
#endif
  if (need_scene && !has_scene) {
    throw Error("the replay viewer draws the loco-manipulation tasks; '" + config.string("task") +
                "' has no 3-D scene");
  }

  nlohmann::json frames = nlohmann::json::array();
  Eigen::MatrixXf actions;
  double ret = 0;
  int steps = 0;
  for (; steps <= spec.max_episode_steps; ++steps) {
    policy.act(env->batch().obs, actions);
    env->step(actions);
    const rl::StepBatch& b = env->batch();
    ret += b.reward[0];
    std::vector<float> row(b.trace.col(0).data(), b.trace.col(0).data() + b.trace.rows());
    frames.push_back({{"t", (steps + 1) * spec.control_dt},
                      {"mode_from", b.mode_from[0]},
                      {"mode_to", b.mode_to[0]},
                      {"mode", b.mode_to[0]},
                      {"state", row},
                      {"action", values(actions.col(0))}});
    const bool done = b.terminated[0] || b.truncated[0];
    // What the actuators were asked for and gave (why a joint gives way: a target far from the
    // joint's angle, or a torque at its limit). Not in the last frame, after the env's reset.
    if (loco && !done) {
      frames.back()["joint_target"] = values(loco->joint_targets().col(0));
      frames.back()["joint_velocity"] = values(loco->pool().state().joint_vel.row(0));
      frames.back()["joint_torque"] = values(loco->pool().state().joint_torque.row(0));
      frames.back()["joint_at_limit"] = values(loco->pool().state().joint_at_limit.row(0));
    }
#ifdef OGMP_HAVE_VIEWER
    // A finished env has already begun its next episode (same-step reset): its poses are no
    // longer this episode's, so the last frame carries the trace only.
    if (loco && !done) frames.back().update(viewer::frame_poses(loco->bullet_pool(), 0));
#endif
    if (done) break;
  }
  const rl::StepBatch& b = env->batch();
  nlohmann::json metrics = nlohmann::json::object();
  for (size_t k = 0; k < spec.episode_metrics.size(); ++k)
    metrics[spec.episode_metrics[k]] = b.episode_metrics(static_cast<Eigen::Index>(k), 0);

  PlayedEpisode p;
  p.task = config.string("task");
  p.steps = steps + 1;
  p.seconds = (steps + 1) * spec.control_dt;
  p.ret = ret;
  p.terminated = b.terminated[0];
  nlohmann::json& j = p.record;
  j["task"] = p.task;
  if (config.has("robot")) j["robot"] = config.string("robot");
  j["seed"] = seed;
  j["dt"] = spec.control_dt;
  j["modes"] = spec.mode_names;
  j["state_names"] = spec.trace_names;
  if (loco) j["joint_names"] = loco->pool().robot().joint_names;
  j["frames"] = frames;
  j["episode_metrics"] = metrics;
  j["return"] = ret;
  j["outcome"] = p.terminated ? "terminated" : "time limit";
  if (!replay.is_null()) j.update(replay);
  return p;
}

}  // namespace ogmp::app
