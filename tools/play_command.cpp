// `ogmp play`: run one episode of a trained policy (inference only, no oracle in the policy)
// and record the robot's and the object's states, step by step, as JSON for replay.
#include <algorithm>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "app/play_episode.hpp"
#include "common/files.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

struct PlayFlags {
  std::string checkpoint, record;
  long long seed = 1;
  int threads = 1;
};

void play(const PlayFlags& f) {
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(std::max(1, f.threads)));
  const app::PlayedEpisode p = app::play_episode(f.checkpoint, f.seed);
  std::printf("Played %s: %d steps (%.1f s), return %.2f, %s\n", p.task.c_str(), p.steps, p.seconds, p.ret,
              p.terminated ? "terminated" : "time limit");
  const nlohmann::json& metrics = p.record["episode_metrics"];
  for (auto it = metrics.begin(); it != metrics.end(); ++it) std::printf("  %-16s %g\n", it.key().c_str(), it.value().get<double>());
  if (!f.record.empty()) {
    write_file_atomic(f.record, p.record.dump() + "\n");
    std::printf("Wrote %s (%zu frames)\n", f.record.c_str(), p.record["frames"].size());
  }
}

}  // namespace

void add_play_command(CLI::App& app) {
  auto flags = std::make_shared<PlayFlags>();
  CLI::App* cmd = app.add_subcommand("play", "Run one episode of a trained policy and record it for replay");
  cmd->add_option("--checkpoint", flags->checkpoint, "Checkpoint file (e.g. RUN/checkpoints/latest.ckpt)")->required();
  cmd->add_option("--record", flags->record, "Write the episode's states as JSON to this file");
  cmd->add_option("--seed", flags->seed, "Scene seed")->capture_default_str();
  cmd->add_option("--threads", flags->threads, "Worker threads")->capture_default_str();
  cmd->callback([flags] { play(*flags); });
}

}  // namespace ogmp::tools
