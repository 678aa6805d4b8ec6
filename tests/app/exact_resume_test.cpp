// Exact resume on the Bullet tasks: a run stopped at its checkpoint and resumed logs the same
// metrics.csv as the run that went straight through (every column but the wall-time ones) and
// ends with the same checkpoint; a checkpoint of an older build, without the worlds' state,
// still resumes, with new episodes and a warning that says so.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/trainer.hpp"
#include "common/bytes.hpp"
#include "rl/checkpoint.hpp"
#include "tests/support/temp_dir.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A few envs and short episodes (1 s = 30 steps), so that episodes end and begin on both sides
// of the checkpoint, with a small recurrent policy as the tasks train.
app::RunRequest small_run(const std::string& task, const std::string& iterations,
                          const std::string& threads) {
  app::RunRequest r;
  r.task = task;
  // (std::string(...): GCC 12 warns falsely, -Wrestrict, on assigning these literals here.)
  r.robot = std::string("berkeley_humanoid");
  r.envs = std::string("6");
  r.threads = threads;
  r.iterations = iterations;
  r.sets = {"train.checkpoint_every=2",
            "train.steps_per_env=16",
            "robots.berkeley_humanoid.episode_length_s=1.0",
            "policy.actor_hidden=[16]",
            "policy.critic_hidden=[16]",
            "policy.memory_hidden=8",
            "ppo.num_learning_epochs=2",
            "ppo.num_mini_batches=2",
            "ppo.chunk_size=32"};
  return r;
}

void train(app::RunRequest r) {
  app::Trainer trainer(app::plan_run(r));
  CHECK(trainer.resume_warning() == "");
  trainer.open_run_directory();
  trainer.train({});
}

// metrics.csv without the columns that measure wall time.
std::vector<std::vector<std::string>> metrics_without_wall_time(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (keep.empty()) {
      for (const std::string& name : cells)
        keep.push_back(name != "steps_per_s" && name.rfind("seconds_", 0) != 0);
    }
    std::vector<std::string> kept;
    for (size_t c = 0; c < cells.size(); ++c) {
      if (c < keep.size() && keep[c]) kept.push_back(cells[c]);
    }
    rows.push_back(kept);
  }
  return rows;
}

}  // namespace

TEST_CASE("a stopped and resumed Bullet run equals the uninterrupted one",
          "[app][resume][integration]") {
  for (const std::string task : {"soccer-kick", "move-box"}) {
    INFO(task);
    test::TempDir dir("exact_resume");
    app::RunRequest straight = small_run(task, "4", "2");
    straight.out = (dir / "straight").string();
    train(straight);

    app::RunRequest half = small_run(task, "2", "2");
    half.out = (dir / "resumed").string();
    train(half);
    app::RunRequest resume;
    resume.task = task;
    resume.resume = half.out;
    resume.iterations = std::string("4");
    // Another thread count: neither the replay nor the learner depends on it.
    resume.threads = std::string("1");
    train(resume);

    const auto a = metrics_without_wall_time(dir / "straight" / "metrics.csv");
    const auto b = metrics_without_wall_time(dir / "resumed" / "metrics.csv");
    REQUIRE(a.size() == 5);  // header + 4 iterations
    CHECK(a == b);

    // The whole checkpoint: networks, optimiser, normaliser, random streams, memory, episode
    // sums and the env's state (tasks, worlds) — all but the config's iteration count.
    const rl::Checkpoint ca =
        rl::Checkpoint::read(dir / "straight" / "checkpoints" / "latest.ckpt");
    const rl::Checkpoint cb = rl::Checkpoint::read(dir / "resumed" / "checkpoints" / "latest.ckpt");
    for (const char* section :
         {"policy.spec", "policy.params", "normalizer.mean", "normalizer.var", "normalizer.count",
          "adam.m", "adam.v", "counters", "env_steps", "learning_rate", "action_rng",
          "running_return", "running_length", "episode_window", "memory.actor_state",
          "memory.critic_state", "env_state"}) {
      INFO(section);
      CHECK(ca.get(section) == cb.get(section));
    }
  }
}

TEST_CASE("a Bullet checkpoint without world state resumes with new episodes and a warning",
          "[app][resume][integration]") {
  test::TempDir dir("legacy_resume");
  app::RunRequest first = small_run("soccer-kick", "2", "1");
  first.out = (dir / "run").string();
  train(first);
  // Builds before exact resume saved only the seed, the reset count and the evaluation flag.
  const fs::path ckpt = dir / "run" / "checkpoints" / "latest.ckpt";
  rl::Checkpoint ck = rl::Checkpoint::read(ckpt);
  ByteWriter legacy;
  legacy.value(uint64_t{42}).value(uint64_t{3}).value(uint8_t{0});
  ck.put("env_state", std::move(legacy).str());
  fs::remove(ckpt);
  ck.write(ckpt);

  app::RunRequest resume;
  resume.task = std::string("soccer-kick");
  resume.resume = first.out;
  resume.iterations = std::string("3");
  app::Trainer trainer(app::plan_run(resume));
  CHECK_THAT(trainer.resume_warning(), Contains("no Bullet world state") &&
                                           Contains("older build") &&
                                           Contains("start new episodes"));
  trainer.open_run_directory();
  CHECK(trainer.train({}).iterations_trained == 1);
}
