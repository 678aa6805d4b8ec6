#pragma once
// `ogmp eval --sweep`: one evaluation (the same episodes and seed) of each of a run's kept
// checkpoints, so that a checkpoint can be chosen on a selection seed and then reported on
// another. Success swings between neighbouring checkpoints of a loco-manipulation run by tens of
// points, so the last checkpoint is not necessarily the one to keep.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/eval_report.hpp"
#include "common/config.hpp"

namespace ogmp::app {

struct SweepCheckpoint {
  long long iteration = 0;
  std::filesystem::path file;
};

// The run's checkpoints/iter_N.ckpt with N a multiple of `every`, and checkpoints/latest.ckpt
// where its iteration is not among them (a committed run keeps only that one), lowest iteration
// first. Files that do not read are left out and named in `skipped` ("name: why").
std::vector<SweepCheckpoint> sweep_checkpoints(const std::filesystem::path& run_dir, int every,
                                               std::vector<std::string>& skipped);

struct SweepRow {
  long long iteration = 0;
  std::filesystem::path file;
  // The evaluation JSON's scalar figures (app::eval_json): mean_return, mean_length, every
  // <metric>_rate and avg_<count metric>.
  nlohmann::json figures;
};

struct SweepResult {
  std::string task;
  uint64_t seed = 0;
  int episodes = 0;
  bool sampled_actions = false;
  std::vector<SweepRow> rows;        // lowest iteration first
  std::vector<std::string> skipped;  // checkpoints that did not read, "name: why"
  // The row to choose: highest success rate, then fewest falls, then the later iteration
  // (highest mean return where the task has no success metric). -1 without rows.
  int best() const;
};

struct SweepRequest {
  std::filesystem::path run_dir;
  int every = 1;
  EvalRequest eval;
  bool sample_actions = false;  // actions drawn around the means, as training draws them
};

// Evaluates every checkpoint sweep_checkpoints() names under `config` (the run's, with any
// solver flags applied), listed once at the start (a run still training adds files meanwhile).
// `on_start` is called with how many were listed, before the first evaluation; `on_row` after
// each one (row, rows done, rows in all). Throws ogmp::Error when the run has no checkpoint that
// reads.
SweepResult run_checkpoint_sweep(
    const Config& config, const SweepRequest& request,
    const std::function<void(const SweepRow&, size_t, size_t)>& on_row = {},
    const std::function<void(size_t)>& on_start = {});

// {task, seed, episodes, sampled_actions, checkpoints: [{iteration, checkpoint, figures...}],
// best: {iteration, checkpoint}, skipped: [...]}
nlohmann::json sweep_json(const SweepResult& s);
// One line per checkpoint: iteration, checkpoint, then every figure (the same columns per row).
std::string sweep_csv(const SweepResult& s);
// Success and fall rates (and mean return) against the iteration.
std::string sweep_svg(const SweepResult& s, const std::string& title);
// The table on stdout, with the row to choose marked.
void print_sweep_table(const SweepResult& s);

}  // namespace ogmp::app
