// `ogmp play`: run one episode of a trained policy (inference only, no oracle in the policy)
// and record the robot's and the object's states, step by step, as JSON for replay; on the
// loco-manipulation tasks with every robot body's pose and the scene's geometry
// (docs/replay-format.md), and as a 3-D replay page, keyframe strip or video.
#include <tbb/global_control.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/run_config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "rl/policy.hpp"
#include "tasks/task_factory.hpp"
#include "tools/commands.hpp"
#ifdef OGMP_HAVE_ONNX
#include "interop/run_deployment.hpp"
#endif
#ifdef OGMP_HAVE_VIEWER
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tools/replay_outputs.hpp"
#include "viewer/replay_file.hpp"
#include "viewer/replay_recording.hpp"
#endif

namespace ogmp::tools {
namespace {

struct PlayFlags {
  std::string checkpoint, record;
  long long seed = 1;
  int threads = 1;
#ifdef OGMP_HAVE_VIEWER
  ReplayOutputs outputs;
#endif
  // An external policy instead of a checkpoint: an ONNX file, played on --task/--robot.
  std::string policy, task, robot, joint_order = "ours";
  std::vector<std::string> sets;
};

void play_episode(const PlayFlags& f, const Config& config, rl::InferencePolicy& policy,
                  const std::string& source);

void play(const PlayFlags& f) {
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(std::max(1, f.threads)));
#ifdef OGMP_HAVE_VIEWER
  check_replay_outputs(f.outputs);
#endif
  if (!f.policy.empty()) {
    if (!f.checkpoint.empty()) throw Error("give either --policy FILE.onnx or --checkpoint FILE");
    if (f.task.empty())
      throw Error("--policy needs --task (and --robot for a loco-manipulation task)");
#ifndef OGMP_HAVE_ONNX
    throw Error(std::string("--policy: ") + kOnnxMissing);
#else
    app::ConfigSources src;
    src.task = f.task;
    src.sets = f.sets;
    if (!f.robot.empty()) {
      src.shortcuts.emplace_back("robot", "--robot " + f.robot);
      src.shortcut_values.push_back(f.robot);
    }
    const Config config = app::resolve_config(src);
    const auto policy = interop::load_external_policy(f.policy, config, f.joint_order);
    return play_episode(f, config, *policy, f.policy);
#endif
  }
  if (f.checkpoint.empty())
    throw Error("play needs --checkpoint FILE (or --policy FILE.onnx --task T)");
  if (!f.task.empty() || !f.robot.empty() || !f.sets.empty())
    throw Error("--task, --robot and --set go with --policy; a checkpoint keeps its own");
  if (!std::filesystem::exists(f.checkpoint))
    throw Error("checkpoint '" + f.checkpoint + "' does not exist");
  rl::Policy policy(f.checkpoint);
  if (policy.config_toml().empty())
    throw Error("checkpoint '" + f.checkpoint + "' holds no run configuration");
  // The stored configuration, read against its task's defaults so the schema still applies.
  const Config stored =
      Config::from_string(policy.config_toml(), f.checkpoint + " (stored config)");
  Config config = tasks::load_task_config(stored.string("task"));
  config.overlay_string(policy.config_toml(), f.checkpoint + " (stored config)");
  play_episode(f, config, policy, f.checkpoint);
}

void play_episode(const PlayFlags& f, const Config& config, rl::InferencePolicy& policy,
                  const std::string& source) {
  auto env = tasks::make_env(config, 1);
  const rl::EnvSpec& spec = env->spec();
  env->set_evaluation(true);
  env->reset(static_cast<uint64_t>(f.seed));
  policy.reset_all();

  // The 3-D replay: the scene once, then every step's body poses as the engine left them.
  nlohmann::json replay;
#ifdef OGMP_HAVE_VIEWER
  const auto* loco = dynamic_cast<const tasks::LocoManipulationEnv*>(env.get());
  if (loco) {
    replay["format"] = viewer::kReplayFormat;
    replay["format_version"] = viewer::kReplayFormatVersion;
    replay["geometry"] = viewer::scene_json(loco->pool());
    replay["target"] =
        viewer::target_json(loco->target().col(0), loco->settings().success.detach_threshold);
    nlohmann::json initial = viewer::frame_poses(loco->pool(), 0);
    initial["t"] = 0.0;
    initial["mode"] = env->batch().mode_to[0];
    replay["initial"] = initial;
  } else if (f.outputs.any()) {
    throw Error("the replay viewer draws the loco-manipulation tasks; '" + config.string("task") +
                "' has no 3-D scene");
  }
#endif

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
                      {"state", row}});
    const bool done = b.terminated[0] || b.truncated[0];
#ifdef OGMP_HAVE_VIEWER
    // A finished env has already begun its next episode (same-step reset): its poses are no
    // longer this episode's, so the last frame carries the trace only.
    if (loco && !done) frames.back().update(viewer::frame_poses(loco->pool(), 0));
#endif
    if (done) break;
  }
  const rl::StepBatch& b = env->batch();
  nlohmann::json metrics = nlohmann::json::object();
  for (size_t k = 0; k < spec.episode_metrics.size(); ++k)
    metrics[spec.episode_metrics[k]] = b.episode_metrics(static_cast<Eigen::Index>(k), 0);
  std::printf("Played %s: %d steps (%.1f s), return %.2f, %s\n", config.string("task").c_str(),
              steps + 1, (steps + 1) * spec.control_dt, ret,
              b.terminated[0] ? "terminated" : "time limit");
  for (auto it = metrics.begin(); it != metrics.end(); ++it)
    std::printf("  %-16s %g\n", it.key().c_str(), it.value().get<double>());
  const bool wants_replay =
#ifdef OGMP_HAVE_VIEWER
      f.outputs.any();
#else
      false;
#endif
  if (!f.record.empty() || wants_replay) {
    nlohmann::json j;
    j["task"] = config.string("task");
    if (config.has("robot")) j["robot"] = config.string("robot");
    j[f.policy.empty() ? "checkpoint" : "policy"] = source;
    j["seed"] = f.seed;
    j["dt"] = spec.control_dt;
    j["modes"] = spec.mode_names;
    j["state_names"] = spec.trace_names;
    j["frames"] = frames;
    j["episode_metrics"] = metrics;
    j["return"] = ret;
    j["outcome"] = b.terminated[0] ? "terminated" : "time limit";
    if (!replay.is_null()) j.update(replay);
    if (!f.record.empty()) {
      write_file_atomic(f.record, j.dump() + "\n");
      std::printf("Wrote %s (%zu frames)\n", f.record.c_str(), frames.size());
    }
#ifdef OGMP_HAVE_VIEWER
    if (wants_replay) {
      viewer::check_replay(j, "the episode just played");
      write_replay_outputs(j, f.outputs);
    }
#endif
  }
}

}  // namespace

void add_play_command(CLI::App& app) {
  auto flags = std::make_shared<PlayFlags>();
  CLI::App* cmd =
      app.add_subcommand("play", "Run one episode of a trained policy and record it for replay");
  cmd->add_option("--checkpoint", flags->checkpoint,
                  "Checkpoint file (e.g. RUN/checkpoints/latest.ckpt)");
  cmd->add_option("--policy", flags->policy,
                  "Play an ONNX policy (Isaac Lab's export convention) instead of a checkpoint");
  cmd->add_option("--task", flags->task, "With --policy: the task to play it on");
  cmd->add_option("--robot", flags->robot, "With --policy: the robot (loco-manipulation tasks)");
  cmd->add_option("--joint-order", flags->joint_order,
                  "With --policy: the policy's joint order, ours or isaac_lab (breadth-first)")
      ->capture_default_str();
  cmd->add_option("--set", flags->sets, "With --policy: override one task key (repeatable)");
  cmd->add_option("--record", flags->record, "Write the episode's states as JSON to this file");
  cmd->add_option("--seed", flags->seed, "Scene seed")->capture_default_str();
  cmd->add_option("--threads", flags->threads, "Worker threads")->capture_default_str();
#ifdef OGMP_HAVE_VIEWER
  add_replay_output_flags(*cmd, flags->outputs, /*html_flag=*/true);
#endif
  cmd->callback([flags] { play(*flags); });
}

}  // namespace ogmp::tools
