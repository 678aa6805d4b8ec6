// `ogmp eval`: evaluate a run's policy (inference only, no oracle in the policy) and report it.
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/checkpoint_sweep.hpp"
#include "app/eval_report.hpp"
#include "app/mode_policies.hpp"
#include "app/physics_choice.hpp"
#include "app/run_config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"
#include "rl/policy.hpp"
#include "rl/sampled_action_controller.hpp"
#include "tools/commands.hpp"
#ifdef OGMP_HAVE_ONNX
#include "interop/run_deployment.hpp"
#endif

namespace ogmp::tools {
namespace {

struct EvalFlags {
  std::string run, checkpoint, json, plots;
  std::vector<std::string> mode_policies;
  int episodes = 0;
  long long seed = -1;
  int threads = 0;
  // An external policy instead of a run: an ONNX file, evaluated on --task/--robot.
  std::string policy, task, robot, joint_order = "ours";
  std::vector<std::string> sets;
  std::string physics = app::kDefaultPhysics;
  // Re-evaluates a run under another contact solver (env.contact_solver); empty: the run's.
  std::string contact_solver;
  // Re-evaluates under other solver settings (env.solver_iterations, env.contact_reduction);
  // unset: the run's.
  int solver_iterations = 0;
  bool contact_reduction = false;
  // The rho bounds end episodes as in training (eval.rho_terminations): which one ends them.
  bool rho_terminations = false;
  // Actions drawn from the policy's Gaussian, as training draws them (a run's policy only).
  bool sample_actions = false;
  // Every kept checkpoint of the run (iter_N with N a multiple of `every`, and latest.ckpt).
  bool sweep = false;
  int every = 0;
  std::string csv;
};

// One --set change to a run's stored config, for this evaluation only.
struct ConfigChange {
  std::string key, run_value, eval_value;
};

// --set on a run: each assignment lays over the run's own config (not the task defaults), so
// one key can change while everything the run trained with stays. The task and robot stay the
// run's: its policy was trained for them. Says each change before the table, and returns them
// for the JSON.
std::vector<ConfigChange> apply_run_sets(const EvalFlags& f, Config& config,
                                         const std::string& what) {
  // Keys a flag of their own sets after --set: two values for one key would leave the JSON's
  // record of the change wrong, so one of the two is refused.
  const std::pair<const char*, bool> flagged[] = {
      {"eval.seed", f.seed >= 0},
      {"eval.episodes", f.episodes > 0},
      {"eval.rho_terminations", f.rho_terminations},
      {"env.contact_solver", !f.contact_solver.empty()},
      {"env.solver_iterations", f.solver_iterations > 0},
      {"env.contact_reduction", f.contact_reduction}};
  const Config run = config;
  std::vector<ConfigChange> changes;
  for (const std::string& s : f.sets) {
    const std::string key = s.substr(0, s.find('='));
    for (const auto& [flag_key, given] : flagged)
      if (given && key == flag_key)
        throw Error("--set " + s + ": " + key + " is also set by its own flag; pass one of them");
    for (const ConfigChange& earlier : changes)
      if (earlier.key == key) throw Error("--set " + s + ": " + key + " is set twice");
    if (key == "task" || key == "robot") {
      throw Error("--set " + s + ": " + what + " was trained for " + key + " '" +
                  config.string(key) + "'; evaluate another run, or an ONNX file with --policy");
    }
    const std::string before = run.has(key) ? run.value_text(key) : "";
    config.set(s);
    changes.push_back({key, before, config.value_text(key)});
  }
  if (!changes.empty()) {
    std::printf("Evaluating %s with %zu change%s to its config:\n", what.c_str(), changes.size(),
                changes.size() == 1 ? "" : "s");
    for (const ConfigChange& c : changes)
      std::printf("  %s: %s -> %s\n", c.key.c_str(), c.run_value.c_str(), c.eval_value.c_str());
  }
  return changes;
}

void note_config_changes(nlohmann::json& j, const std::vector<ConfigChange>& changes) {
  if (changes.empty()) return;
  nlohmann::json list = nlohmann::json::array();
  for (const ConfigChange& c : changes)
    list.push_back({{"key", c.key}, {"run", c.run_value}, {"eval", c.eval_value}});
  j["config_changes"] = list;
}

void apply_rho_terminations(const EvalFlags& f, Config& config) {
  if (f.rho_terminations) config.set("eval.rho_terminations=true", "--rho-terminations");
}

app::EvalRequest eval_request(const EvalFlags& f, const Config& config) {
  app::EvalRequest req;
  req.episodes =
      f.episodes > 0 ? f.episodes : static_cast<int>(config.integer("eval.episodes", 1, 1 << 20));
  req.seed = f.seed >= 0 ? static_cast<uint64_t>(f.seed)
                         : static_cast<uint64_t>(config.integer("eval.seed", 0));
  req.physics = f.physics;
  return req;
}

// Another engine than Bullet: said above the table and kept in the JSON (a Bullet evaluation's
// output is what it was before --physics existed).
void announce_physics(const app::EvalRequest& req) {
  if (req.physics != app::kDefaultPhysics)
    std::printf("Physics: %s\n", app::physics_description(req.physics).c_str());
}

void note_physics(nlohmann::json& j, const app::EvalRequest& req) {
  if (req.physics != app::kDefaultPhysics) j["physics"] = app::physics_description(req.physics);
}

// What the ogmp contact solver did over an evaluation (nothing where Bullet's solver ran).
void print_contact_counters(const engine::SharedSolverCounters& contacts) {
  if (contacts.solves <= 0) return;
  const double per = 1.0 / double(contacts.solves);
  std::printf(
      "  ogmp contact solver: %lld solves, %.3f manifold points solved and %.3f left out by "
      "the contact reduction per solve (%.2f %% of the points within reach), last-iteration PGS "
      "residual mean %.6f m/s, max %.4f\n",
      contacts.solves, double(contacts.points_solved) * per, double(contacts.points_reduced) * per,
      100.0 * double(contacts.points_reduced) /
          double(std::max(1LL, contacts.points_solved + contacts.points_reduced)),
      contacts.residual_sum * per, contacts.residual_max);
}

void note_contact_counters(nlohmann::json& j, const engine::SharedSolverCounters& contacts) {
  if (contacts.solves <= 0) return;
  j["ogmp_contact_solver"] = {
      {"solves", contacts.solves},
      {"points_solved", contacts.points_solved},
      {"points_reduced", contacts.points_reduced},
      {"pgs_residual_mean_m_per_s", contacts.residual_sum / double(contacts.solves)},
      {"pgs_residual_max_m_per_s", contacts.residual_max}};
}

// What an evaluation counts beside its episodes, printed under its table and kept in its JSON:
// the ogmp contact solver's counters, per joint the share of steps at its torque limit and its
// chatter, and per mode the base's and the object's speeds (the last two loco-manipulation only).
struct StepReports {
  engine::SharedSolverCounters contacts;
  app::ActuatorStats limits;
  app::ModeMotion motion;

  void print() const {
    app::print_actuator_stats(limits);
    app::print_mode_motion(motion);
    print_contact_counters(contacts);
  }
  void note(nlohmann::json& j) const {
    note_contact_counters(j, contacts);
    if (!limits.joints.empty()) j.update(app::actuator_stats_json(limits));
    j.update(app::mode_motion_json(motion));
  }
};

// --contact-solver, --solver-iterations and --contact-reduction onto the config of `what` (a run,
// or the multi-policy baseline's shared config).
void apply_solver_flags(const EvalFlags& f, Config& config, const std::string& what) {
  if (!f.contact_solver.empty()) {
    if (!config.has("env.contact_solver"))
      throw Error("--contact-solver: run " + what + " (task " + config.string("task") +
                  ") has no Bullet contacts to solve (no env.contact_solver key)");
    config.set("env.contact_solver=" + f.contact_solver, "--contact-solver " + f.contact_solver);
  }
  const bool solver_settings = f.solver_iterations > 0 || f.contact_reduction;
  if (solver_settings && !config.has("env.solver_iterations"))
    throw Error("--solver-iterations, --contact-reduction: run " + what + " (task " +
                config.string("task") + ") has no Bullet contacts to solve");
  if (f.solver_iterations > 0) {
    const std::string n = std::to_string(f.solver_iterations);
    config.set("env.solver_iterations=" + n, "--solver-iterations " + n);
  }
  if (f.contact_reduction) config.set("env.contact_reduction=true", "--contact-reduction");
}

// The multi-policy baseline: one run per oracle mode, switched by the oracle.
void eval_mode_policies(const EvalFlags& f) {
  if (!f.checkpoint.empty())
    throw Error("--checkpoint names one policy; a multi-policy evaluation uses each run's latest");
  const app::ModePolicies mp =
      f.mode_policies.empty()
          ? app::read_mode_policies_dir(f.run)
          : app::resolve_mode_policies(app::parse_mode_policy_flags(f.mode_policies));
  // The physics settings are the first mode's run's (app::resolve_mode_policies).
  Config config = mp.config;
  const std::vector<ConfigChange> changes = apply_run_sets(f, config, "the multi-policy baseline");
  apply_solver_flags(f, config, mp.runs.front().string());
  apply_rho_terminations(f, config);
  app::EvalRequest req;
  req.episodes =
      f.episodes > 0 ? f.episodes : static_cast<int>(config.integer("eval.episodes", 1, 1 << 20));
  req.seed = f.seed >= 0 ? static_cast<uint64_t>(f.seed)
                         : static_cast<uint64_t>(config.integer("eval.seed", 0));
  req.physics = f.physics;
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(threads));
  auto controller = app::load_mode_policies(mp);
  const std::string task = config.string("task");
  std::printf("Multi-policy evaluation of %s:", task.c_str());
  for (size_t k = 0; k < mp.modes.size(); ++k)
    std::printf(" %s=%s", mp.modes[k].c_str(), mp.runs[k].string().c_str());
  std::printf("\n");
  announce_physics(req);
  StepReports reports;
  const rl::EvalResult r = app::run_evaluation(config, *controller, req, f.plots, &reports.contacts,
                                               &reports.limits, &reports.motion);
  app::print_eval_table(r, task, req.seed);
  reports.print();
  if (!f.json.empty()) {
    nlohmann::json j = app::eval_json(r, task, req.seed);
    note_physics(j, req);
    reports.note(j);
    nlohmann::json runs = nlohmann::json::object();
    for (size_t k = 0; k < mp.modes.size(); ++k) runs[mp.modes[k]] = mp.runs[k].string();
    j["mode_policies"] = runs;
    note_config_changes(j, changes);
    write_file_atomic(f.json, j.dump(2) + "\n");
    std::printf("\nWrote %s\n", f.json.c_str());
  }
  if (!f.plots.empty()) std::printf("Wrote plots into %s\n", f.plots.c_str());
}

// `--policy FILE.onnx --task T [--robot R]`: the same evaluation and table as for a run.
void eval_onnx(const EvalFlags& f) {
  if (!f.run.empty() || !f.checkpoint.empty() || !f.mode_policies.empty()) {
    throw Error(
        "--policy evaluates an ONNX file; give either --policy or "
        "--run/--checkpoint/--mode-policies");
  }
  if (f.task.empty())
    throw Error("--policy needs --task (and --robot for a loco-manipulation task)");
#ifndef OGMP_HAVE_ONNX
  throw Error(std::string("--policy: ") + kOnnxMissing);
#else
  Config config = app::task_config(f.task, f.robot, f.sets);
  apply_rho_terminations(f, config);
  const app::EvalRequest req = eval_request(f, config);
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(threads));
  const auto policy = interop::load_external_policy(f.policy, config, f.joint_order);
  announce_physics(req);
  StepReports reports;  // without the contact counters, as this path has always reported
  const rl::EvalResult r =
      app::run_evaluation(config, *policy, req, f.plots, nullptr, &reports.limits, &reports.motion);
  app::print_eval_table(r, f.task, req.seed);
  reports.print();
  if (!f.json.empty()) {
    nlohmann::json j = app::eval_json(r, f.task, req.seed);
    note_physics(j, req);
    reports.note(j);
    j["policy"] = f.policy;
    write_file_atomic(f.json, j.dump(2) + "\n");
    std::printf("\nWrote %s\n", f.json.c_str());
  }
  if (!f.plots.empty()) std::printf("Wrote plots into %s\n", f.plots.c_str());
#endif
}

// `--sweep`: the same evaluation of each kept checkpoint, a table with the best one marked, and
// JSON, CSV and an SVG plot where asked for.
void eval_sweep(const EvalFlags& f, const Config& config, const app::EvalRequest& req,
                const std::vector<ConfigChange>& changes) {
  app::SweepRequest sweep;
  sweep.run_dir = f.run;
  sweep.every = f.every > 0 ? f.every : 1;
  sweep.eval = req;
  sweep.sample_actions = f.sample_actions;
  announce_physics(req);
  const app::SweepResult s = app::run_checkpoint_sweep(
      config, sweep,
      [](const app::SweepRow& row, size_t done, size_t total) {
        std::printf("[%zu/%zu] iteration %lld", done, total, row.iteration);
        if (row.figures.contains("success_rate"))
          std::printf(": success %.1f %%", 100.0 * row.figures["success_rate"].get<double>());
        if (row.figures.contains("fall_rate"))
          std::printf(", falls %.1f %%", 100.0 * row.figures["fall_rate"].get<double>());
        std::printf("\n");
        std::fflush(stdout);
      },
      [&](size_t planned) {
        std::printf("Sweeping %zu checkpoints of %s, %d episodes each, seed %llu\n", planned,
                    f.run.c_str(), req.episodes, static_cast<unsigned long long>(req.seed));
        std::fflush(stdout);
      });
  app::print_sweep_table(s);
  if (!f.json.empty()) {
    nlohmann::json j = app::sweep_json(s);
    note_physics(j, req);
    note_config_changes(j, changes);
    write_file_atomic(f.json, j.dump(2) + "\n");
    std::printf("Wrote %s\n", f.json.c_str());
  }
  if (!f.csv.empty()) {
    write_file_atomic(f.csv, app::sweep_csv(s));
    std::printf("Wrote %s\n", f.csv.c_str());
  }
  if (!f.plots.empty()) {
    std::filesystem::create_directories(f.plots);
    const std::filesystem::path svg = std::filesystem::path(f.plots) / "checkpoint_sweep.svg";
    write_file_atomic(svg, app::sweep_svg(s, "Checkpoint sweep of " + f.run + " (seed " +
                                                 std::to_string(req.seed) + ")"));
    std::printf("Wrote %s\n", svg.string().c_str());
  }
}

void eval(const EvalFlags& f) {
  app::check_physics(f.physics);
  if (!f.sweep && (f.every > 0 || !f.csv.empty()))
    throw Error("--every and --csv go with --sweep (every kept checkpoint of a run)");
  if (f.sweep &&
      (f.run.empty() || !f.checkpoint.empty() || !f.policy.empty() || !f.mode_policies.empty())) {
    throw Error(
        "--sweep evaluates every kept checkpoint of one run: give --run DIR, without "
        "--checkpoint, --policy or --mode-policies");
  }
  if (!f.policy.empty() && f.sample_actions)
    throw Error("--sample-actions needs a run's policy (an ONNX policy has no action deviations)");
  if (!f.policy.empty()) return eval_onnx(f);
  if (!f.task.empty() || !f.robot.empty()) {
    throw Error(
        "--task and --robot go with --policy; a run keeps its own (change other keys of its "
        "config with --set)");
  }
  if (!f.mode_policies.empty() && !f.run.empty())
    throw Error("pass either --run or --mode-policies, not both");
  if (f.mode_policies.empty() && f.run.empty()) {
    throw Error(
        "--run is required (or --mode-policies for the multi-policy baseline, or --policy "
        "FILE.onnx --task T)");
  }
  if (f.sample_actions && (!f.mode_policies.empty() || app::is_mode_policies_dir(f.run))) {
    throw Error(
        "--sample-actions draws around one policy's means with its deviations: use it with "
        "--run of a single policy, not the multi-policy baseline");
  }
  if (f.sweep && app::is_mode_policies_dir(f.run))
    throw Error("--sweep: " + f.run + " is a multi-policy baseline; sweep each mode's run instead");
  if (!f.mode_policies.empty() || app::is_mode_policies_dir(f.run)) return eval_mode_policies(f);
  Config config = app::load_run_config(f.run);
  const std::vector<ConfigChange> changes = apply_run_sets(f, config, "run " + f.run);
  apply_solver_flags(f, config, f.run);
  apply_rho_terminations(f, config);
  const app::EvalRequest req = eval_request(f, config);
  const int threads = f.threads > 0 ? f.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(threads));
  if (f.sweep) return eval_sweep(f, config, req, changes);
  const std::filesystem::path ckpt =
      f.checkpoint.empty() ? rl::latest_checkpoint(f.run) : std::filesystem::path(f.checkpoint);
  rl::Policy policy(ckpt);
  const std::string task = config.string("task");
  announce_physics(req);
  rl::PolicyController means(policy);
  rl::SampledActionController sampled(means, policy.action_std(), req.seed);
  rl::Controller& controller = f.sample_actions ? static_cast<rl::Controller&>(sampled) : means;
  StepReports reports;
  rl::EvalResult r = app::run_evaluation(config, controller, req, f.plots, &reports.contacts,
                                         &reports.limits, &reports.motion);
  r.sampled_actions = f.sample_actions;
  app::print_eval_table(r, task, req.seed);
  reports.print();
  if (!f.json.empty()) {
    nlohmann::json j = app::eval_json(r, task, req.seed);
    note_physics(j, req);
    reports.note(j);
    j["checkpoint"] = ckpt.string();
    note_config_changes(j, changes);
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
                  "Run directory written by `ogmp train` (or one holding mode_policies.toml: the "
                  "multi-policy baseline)");
  cmd->add_option(
         "--mode-policies", flags->mode_policies,
         "Multi-policy baseline: one run per oracle mode, e.g. reach=DIR,manipulate=DIR,detach=DIR")
      ->delimiter(',');
  cmd->add_option("--checkpoint", flags->checkpoint, "Checkpoint file (default: the run's latest)");
  cmd->add_option("--episodes", flags->episodes, "Episodes to evaluate (default: eval.episodes)")
      ->check(positive_count());
  cmd->add_option("--seed", flags->seed, "Evaluation seed (default: eval.seed)");
  cmd->add_option("--threads", flags->threads, "Worker threads, 0 = all cores")
      ->check(thread_count());
  cmd->add_option("--json", flags->json, "Write the results as JSON to this file");
  cmd->add_option(
      "--plots", flags->plots,
      "Write SVG plots (transition heatmap, trajectories; with --sweep: checkpoint_sweep.svg) "
      "into this directory");
  cmd->add_option("--contact-solver", flags->contact_solver,
                  "Evaluate the run under this contact solver (bullet or ogmp) instead of its "
                  "env.contact_solver: the same policy on the other solver's physics")
      ->check(CLI::IsMember({"bullet", "ogmp"}));
  cmd->add_option(
         "--solver-iterations", flags->solver_iterations,
         "Evaluate with this many PGS iterations instead of the run's env.solver_iterations")
      ->check(positive_count());
  cmd->add_flag("--contact-reduction", flags->contact_reduction,
                "Evaluate with env.contact_reduction on (needs the ogmp solver)");
  cmd->add_flag("--sample-actions", flags->sample_actions,
                "Draw each action from the policy's Gaussian as training does (with "
                "--rho-terminations: episodes as training runs them; a run's policy only)");
  cmd->add_flag("--rho-terminations", flags->rho_terminations,
                "Keep training's reference (rho) terminations on and report which bound ends the "
                "episodes (why training episodes end early)");
  cmd->add_flag(
      "--sweep", flags->sweep,
      "Evaluate every kept checkpoint of the run (checkpoints/iter_N.ckpt and latest.ckpt) "
      "with the same episodes and seed, and mark the best: choose on one seed, report on "
      "another");
  cmd->add_option("--every", flags->every,
                  "With --sweep: only iter_N.ckpt with N a multiple of this (latest.ckpt always)")
      ->check(positive_count());
  cmd->add_option("--csv", flags->csv, "With --sweep: write one row per checkpoint as CSV");
  cmd->add_option("--policy", flags->policy,
                  "Evaluate an ONNX policy (Isaac Lab's export convention) instead of a run");
  cmd->add_option("--task", flags->task, "With --policy: the task to evaluate it on");
  cmd->add_option("--robot", flags->robot, "With --policy: the robot (loco-manipulation tasks)");
  cmd->add_option("--joint-order", flags->joint_order,
                  "With --policy: the policy's joint order, ours or isaac_lab (breadth-first)")
      ->capture_default_str();
  cmd->add_option("--physics", flags->physics,
                  "What steps the worlds: bullet (training's engine) or mujoco (sim-to-sim, "
                  "loco-manipulation tasks, where built with libmujoco-dev)")
      ->capture_default_str();
  cmd->add_option(
      "--set", flags->sets,
      "Override one config key, e.g. --set env.eval_joint_offset=0 (repeatable): with --policy "
      "over the task's defaults; with --run over the run's own config, for this evaluation "
      "only (printed, and kept in the JSON as config_changes)");
  cmd->callback([flags] { eval(*flags); });
}

}  // namespace ogmp::tools
