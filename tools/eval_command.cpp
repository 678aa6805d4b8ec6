// `ogmp eval`: evaluate a run's policy (inference only, no oracle in the policy) and report it.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "app/eval_report.hpp"
#include "app/mode_policies.hpp"
#include "app/run_config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "rl/policy.hpp"
#include "tools/commands.hpp"

namespace ogmp::tools {
namespace {

struct EvalFlags {
  std::string run, checkpoint, json, plots;
  std::vector<std::string> mode_policies;
  int episodes = 0;
  long long seed = -1;
  int threads = 0;
};

// The multi-policy baseline: one run per oracle mode, switched by the oracle.
void eval_mode_policies(const EvalFlags& f) {
  if (!f.checkpoint.empty()) throw Error("--checkpoint names one policy; a multi-policy evaluation uses each run's latest");
  const app::ModePolicies mp = f.mode_policies.empty() ? app::read_mode_policies_dir(f.run)
                                                  : app::resolve_mode_policies(app::parse_mode_policy_flags(f.mode_policies));
  app::EvalRequest req;
  req.episodes = f.episodes > 0 ? f.episodes : static_cast<int>(mp.config.integer("eval.episodes", 1));
  req.seed = f.seed >= 0 ? static_cast<uint64_t>(f.seed) : static_cast<uint64_t>(mp.config.integer("eval.seed", 0));
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  auto controller = app::load_mode_policies(mp);
  const std::string task = mp.config.string("task");
  std::printf("Multi-policy evaluation of %s:", task.c_str());
  for (size_t k = 0; k < mp.modes.size(); ++k) std::printf(" %s=%s", mp.modes[k].c_str(), mp.runs[k].string().c_str());
  std::printf("\n");
  const rl::EvalResult r = app::run_evaluation(mp.config, *controller, req, f.plots);
  app::print_eval_table(r, task, req.seed);
  if (!f.json.empty()) {
    nlohmann::json j = app::eval_json(r, task, req.seed);
    nlohmann::json runs = nlohmann::json::object();
    for (size_t k = 0; k < mp.modes.size(); ++k) runs[mp.modes[k]] = mp.runs[k].string();
    j["mode_policies"] = runs;
    write_file_atomic(f.json, j.dump(2) + "\n");
    std::printf("\nWrote %s\n", f.json.c_str());
  }
  if (!f.plots.empty()) std::printf("Wrote plots into %s\n", f.plots.c_str());
}

void eval(const EvalFlags& f) {
  if (f.episodes < 0) throw Error("--episodes must be positive, got " + std::to_string(f.episodes));
  if (!f.mode_policies.empty() && !f.run.empty()) throw Error("pass either --run or --mode-policies, not both");
  if (f.mode_policies.empty() && f.run.empty()) throw Error("--run is required (or --mode-policies for the multi-policy baseline)");
  if (!f.mode_policies.empty() || app::is_mode_policies_dir(f.run)) return eval_mode_policies(f);
  const Config config = app::load_run_config(f.run);
  app::EvalRequest req;
  req.episodes = f.episodes > 0 ? f.episodes : static_cast<int>(config.integer("eval.episodes", 1));
  req.seed = f.seed >= 0 ? static_cast<uint64_t>(f.seed) : static_cast<uint64_t>(config.integer("eval.seed", 0));
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
  const std::filesystem::path ckpt = f.checkpoint.empty() ? rl::latest_checkpoint(f.run) : std::filesystem::path(f.checkpoint);
  rl::Policy policy(ckpt);
  const std::string task = config.string("task");
  const rl::EvalResult r = app::run_evaluation(config, policy, req, f.plots);
  app::print_eval_table(r, task, req.seed);
  if (!f.json.empty()) {
    nlohmann::json j = app::eval_json(r, task, req.seed);
    j["checkpoint"] = ckpt.string();
    write_file_atomic(f.json, j.dump(2) + "\n");
    std::printf("\nWrote %s\n", f.json.c_str());
  }
  if (!f.plots.empty()) std::printf("Wrote plots into %s\n", f.plots.c_str());
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto flags = std::make_shared<EvalFlags>();
  CLI::App* cmd = app.add_subcommand("eval", "Evaluate a trained run's policy");
  cmd->add_option("--run", flags->run,
                  "Run directory written by `ogmp train` (or one holding mode_policies.toml: the multi-policy baseline)");
  cmd->add_option("--mode-policies", flags->mode_policies,
                  "Multi-policy baseline: one run per oracle mode, e.g. reach=DIR,manipulate=DIR,detach=DIR")
      ->delimiter(',');
  cmd->add_option("--checkpoint", flags->checkpoint, "Checkpoint file (default: the run's latest)");
  cmd->add_option("--episodes", flags->episodes, "Episodes to evaluate (default: eval.episodes)");
  cmd->add_option("--seed", flags->seed, "Evaluation seed (default: eval.seed)");
  cmd->add_option("--threads", flags->threads, "Worker threads, 0 = all cores");
  cmd->add_option("--json", flags->json, "Write the results as JSON to this file");
  cmd->add_option("--plots", flags->plots, "Write SVG plots (transition heatmap, trajectories) into this directory");
  cmd->callback([flags] { eval(*flags); });
}

}  // namespace ogmp::tools
