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

#include "app/play_episode.hpp"
#include "app/run_config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "rl/policy.hpp"
#include "tools/commands.hpp"
#ifdef OGMP_HAVE_ONNX
#include "interop/run_deployment.hpp"
#endif
#ifdef OGMP_HAVE_VIEWER
#include "tools/replay_outputs.hpp"
#include "viewer/replay_file.hpp"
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

  bool wants_replay() const {
#ifdef OGMP_HAVE_VIEWER
    return outputs.any();
#else
    return false;
#endif
  }
};

// Prints the episode and writes what the flags ask for: the recording, the replay pictures.
void report(const PlayFlags& f, app::PlayedEpisode& played, const std::string& source) {
  std::printf("Played %s: %d steps (%.1f s), return %.2f, %s\n", played.task.c_str(), played.steps,
              played.seconds, played.ret, played.terminated ? "terminated" : "time limit");
  const nlohmann::json& metrics = played.record["episode_metrics"];
  for (auto it = metrics.begin(); it != metrics.end(); ++it)
    std::printf("  %-16s %g\n", it.key().c_str(), it.value().get<double>());
  nlohmann::json& j = played.record;
  j[f.policy.empty() ? "checkpoint" : "policy"] = source;
  if (!f.record.empty()) {
    write_file_atomic(f.record, j.dump() + "\n");
    std::printf("Wrote %s (%zu frames)\n", f.record.c_str(), j["frames"].size());
  }
#ifdef OGMP_HAVE_VIEWER
  if (f.wants_replay()) {
    viewer::check_replay(j, "the episode just played");
    write_replay_outputs(j, f.outputs);
  }
#endif
}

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
    const Config config = app::task_config(f.task, f.robot, f.sets);
    const auto policy = interop::load_external_policy(f.policy, config, f.joint_order);
    app::PlayedEpisode played = app::play_episode(config, *policy, f.seed, f.wants_replay());
    return report(f, played, f.policy);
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
  const Config config =
      app::load_stored_config(policy.config_toml(), f.checkpoint + " (stored config)");
  app::PlayedEpisode played = app::play_episode(config, policy, f.seed, f.wants_replay());
  report(f, played, f.checkpoint);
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
  cmd->add_option("--threads", flags->threads, "Worker threads")
      ->check(positive_count())
      ->capture_default_str();
#ifdef OGMP_HAVE_VIEWER
  add_replay_output_flags(*cmd, flags->outputs, /*html_flag=*/true);
#endif
  cmd->callback([flags] { play(*flags); });
}

}  // namespace ogmp::tools
