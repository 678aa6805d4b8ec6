#include "app/eval_report.hpp"

#include <algorithm>
#include <cstdio>

#include "app/episode_end_state.hpp"
#include "app/eval_plots.hpp"
#include "app/eval_progress.hpp"
#include "app/object_bearing.hpp"
#include "app/physics_choice.hpp"
#include "engine/world_pool.hpp"
#include "tasks/loco_manipulation/loco_manipulation_env.hpp"
#include "tasks/task_factory.hpp"

namespace ogmp::app {
namespace {

// Episode metrics that count events are shown as means; every other metric is a 0/1 rate.
bool is_count(const rl::EvalResult& r, size_t k) {
  return k < r.metric_kinds.size() && r.metric_kinds[k] == rl::MetricKind::kCount;
}

// The causes that ended at least one episode, with their share of the episodes, the median
// length of the episodes each ended, and (with modes) the share that ended in each mode.
void print_end_causes(const rl::EvalResult& r) {
  if (r.end_causes.empty() || r.episodes.empty()) return;
  const std::vector<int> counts = r.end_cause_counts();
  const std::vector<double> medians = r.end_cause_median_lengths();
  const Eigen::MatrixXi by_mode = r.end_causes_by_mode();
  const double n = static_cast<double>(r.episodes.size());
  std::printf("\n  %-20s %10s %12s", "episodes ended by", "share", "median step");
  for (const std::string& m : r.modes) std::printf(" %14s", ("in " + m).c_str());
  std::printf("\n");
  for (size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] == 0) continue;
    std::printf("  %-20s %9.1f%% %12.1f", r.end_causes[k].c_str(), 100.0 * counts[k] / n,
                medians[k]);
    for (Eigen::Index m = 0; m < by_mode.cols(); ++m)
      std::printf(" %13.1f%%", 100.0 * by_mode(static_cast<Eigen::Index>(k), m) / n);
    std::printf("\n");
  }
}

}  // namespace

EvalRequest eval_request_from(const Config& config) {
  EvalRequest r;
  r.episodes = static_cast<int>(config.integer("eval.episodes", 1, 1 << 20));
  r.seed = static_cast<uint64_t>(config.integer("eval.seed", 0));
  return r;
}

namespace {

// The ogmp solver's counters of the env's Bullet worlds so far. Read after every step: the env
// drops its worlds when the evaluation ends.
void read_counters(const rl::VecEnv& env, engine::SharedSolverCounters& out) {
  const auto* loco = dynamic_cast<const tasks::LocoManipulationEnv*>(&env);
  if (loco == nullptr) return;
  if (const auto* bullet = dynamic_cast<const engine::WorldPool*>(&loco->pool()))
    out = engine::shared_solver_counters(*bullet);
}

// Adds this step's clipped actuators of the envs still in their first episode; the envs whose
// episode ended in this step have been reset and are left out.
void count_actuator_stats(const rl::VecEnv& env, const rl::StepBatch& b, const rl::Mask& counted,
                          ActuatorStats& out) {
  const auto* loco = dynamic_cast<const tasks::LocoManipulationEnv*>(&env);
  if (loco == nullptr) return;
  const engine::PoolState& st = loco->pool().state();
  if (out.joints.empty()) {
    out.joints = loco->pool().robot().joint_names;
    out.at_limit.assign(out.joints.size(), 0);
    out.chatter_sum.assign(out.joints.size(), 0.0);
  }
  for (Eigen::Index e = 0; e < counted.size(); ++e) {
    if (!counted(e) || b.terminated(e) || b.truncated(e)) continue;
    ++out.steps;
    for (size_t j = 0; j < out.joints.size(); ++j) {
      out.at_limit[j] += st.joint_at_limit(e, static_cast<Eigen::Index>(j));
      out.chatter_sum[j] += st.joint_chatter(e, static_cast<Eigen::Index>(j));
    }
  }
}

}  // namespace

double ActuatorStats::share(size_t joint) const {
  return steps > 0 ? double(at_limit[joint]) / double(steps) : 0.0;
}

double ActuatorStats::chatter(size_t joint) const {
  return steps > 0 ? chatter_sum[joint] / double(steps) : 0.0;
}

void print_actuator_stats(const ActuatorStats& stats) {
  std::vector<size_t> order;
  for (size_t j = 0; j < stats.joints.size(); ++j)
    if (stats.share(j) >= 0.01 || stats.chatter(j) >= 1.0) order.push_back(j);
  if (order.empty()) return;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return stats.share(a) > stats.share(b); });
  std::printf("\n  %-28s %15s %17s\n", "actuator", "at torque limit", "chatter (rad/s)");
  for (size_t j : order)
    std::printf("  %-28s %14.1f%% %17.2f\n", stats.joints[j].c_str(), 100.0 * stats.share(j),
                stats.chatter(j));
}

nlohmann::json actuator_stats_json(const ActuatorStats& stats) {
  nlohmann::json share = nlohmann::json::object(), chatter = nlohmann::json::object();
  for (size_t k = 0; k < stats.joints.size(); ++k) {
    share[stats.joints[k]] = stats.share(k);
    chatter[stats.joints[k]] = stats.chatter(k);
  }
  return {{"joint_at_limit_share", share}, {"joint_chatter", chatter}};
}

rl::EvalResult run_evaluation(const Config& config, rl::InferencePolicy& policy,
                              const EvalRequest& request, const std::filesystem::path& plots_dir,
                              engine::SharedSolverCounters* contacts, ActuatorStats* limits,
                              ModeMotion* motion) {
  rl::PolicyController controller(policy);
  return run_evaluation(config, controller, request, plots_dir, contacts, limits, motion);
}

rl::EvalResult run_evaluation(const Config& config, rl::Controller& policy,
                              const EvalRequest& request, const std::filesystem::path& plots_dir,
                              engine::SharedSolverCounters* contacts, ActuatorStats* limits,
                              ModeMotion* motion) {
  auto env = make_env_on(config, request.physics, request.episodes);
  if (contacts != nullptr) *contacts = {};
  if (limits != nullptr) *limits = {};
  if (motion != nullptr) *motion = {};
  EvalTraces traces;
  EvalProgress progress(request.episodes, env->spec().max_episode_steps);
  rl::EvalResult r = rl::evaluate(*env, policy, request.seed,
                                  [&](const rl::StepBatch& b, const rl::Mask& counted) {
                                    progress.observe(counted);
                                    if (!plots_dir.empty()) traces.observe(b, counted);
                                    if (contacts != nullptr) read_counters(*env, *contacts);
                                    if (limits != nullptr)
                                      count_actuator_stats(*env, b, counted, *limits);
                                    if (motion != nullptr)
                                      count_mode_motion(*env, b, counted, *motion);
                                  });
  r.rho_terminations =
      config.has("eval.rho_terminations") && config.boolean("eval.rho_terminations");
  if (!plots_dir.empty()) write_eval_plots(plots_dir, config, env->spec(), r, traces);
  return r;
}

nlohmann::json eval_json(const rl::EvalResult& r, const std::string& task, uint64_t seed) {
  nlohmann::json j;
  j["task"] = task;
  j["seed"] = seed;
  j["episodes"] = r.episodes.size();
  j["mean_return"] = r.mean_return;
  j["mean_length"] = r.mean_length;
  nlohmann::json metrics = nlohmann::json::object();
  for (size_t k = 0; k < r.metric_names.size(); ++k) {
    metrics[r.metric_names[k]] = r.metric_means[k];
    j[is_count(r, k) ? "avg_" + r.metric_names[k] : r.metric_names[k] + "_rate"] =
        r.metric_means[k];
  }
  j["metrics"] = metrics;
  j["modes"] = r.modes;
  const Eigen::MatrixXd p = r.transition_probabilities();
  nlohmann::json probs = nlohmann::json::array(), counts = nlohmann::json::array();
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    std::vector<double> prow, crow;
    for (Eigen::Index k = 0; k < p.cols(); ++k) {
      prow.push_back(p(i, k));
      crow.push_back(r.transition_counts(i, k));
    }
    probs.push_back(prow);
    counts.push_back(crow);
  }
  j["transition_matrix"] = probs;
  j["transition_counts"] = counts;
  if (!r.modes.empty()) {
    nlohmann::json entries = nlohmann::json::object();
    const auto me = r.mode_entries();
    for (size_t k = 0; k < r.modes.size(); ++k) {
      entries[r.modes[k]] = {{"episodes", me[k].episodes},
                             {"mean_first_step", me[k].first_step},
                             {"mean_steps_after", me[k].steps_after},
                             {"ended_in", me[k].ended_in}};
    }
    j["mode_entries"] = entries;
  }
  if (!r.end_causes.empty()) {
    // Why the episodes ended, every cause listed (0 included), so scripts need no default.
    nlohmann::json ended = nlohmann::json::object();
    const std::vector<int> counts = r.end_cause_counts();
    for (size_t k = 0; k < r.end_causes.size(); ++k) ended[r.end_causes[k]] = counts[k];
    j["episodes_ended_by"] = ended;
    // The same counts split by the mode each episode ended in, and each cause's median length.
    const Eigen::MatrixXi by_mode = r.end_causes_by_mode();
    const std::vector<double> medians = r.end_cause_median_lengths();
    nlohmann::json split = nlohmann::json::object(), median = nlohmann::json::object();
    for (size_t k = 0; k < r.end_causes.size(); ++k) {
      median[r.end_causes[k]] =
          counts[k] == 0 ? nlohmann::json(nullptr) : nlohmann::json(medians[k]);
      if (by_mode.size() == 0) continue;
      nlohmann::json row = nlohmann::json::object();
      for (size_t m = 0; m < r.modes.size(); ++m)
        row[r.modes[m]] = by_mode(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(m));
      split[r.end_causes[k]] = row;
    }
    if (by_mode.size() != 0) j["episodes_ended_by_mode"] = split;
    j["end_cause_median_length"] = median;
  }
  if (r.rho_terminations) j["rho_terminations"] = true;
  if (r.sampled_actions) j["sampled_actions"] = true;
  const std::vector<double> bearings = object_start_bearings(r);
  if (!bearings.empty())
    j["by_object_start_bearing"] = bearing_bins_json(bearing_bins(r, bearings));
  const std::vector<EpisodeEndState> ends = episode_end_states(r);
  if (!ends.empty()) j["end_state_by_cause"] = end_state_groups_json(end_state_groups(r, ends));
  nlohmann::json per_episode = nlohmann::json::array();
  for (size_t i = 0; i < r.episodes.size(); ++i) {
    const rl::EpisodeRecord& rec = r.episodes[i];
    nlohmann::json e = {{"env", rec.env}, {"length", rec.length}, {"return", rec.ret}};
    if (!bearings.empty()) e["object_start_bearing_deg"] = bearings[i];
    if (!ends.empty()) {
      e["end_robot_to_target_m"] = ends[i].robot_to_target;
      e["end_object_to_target_m"] = ends[i].object_to_target;
      e["end_base_z_m"] = ends[i].base_z;
    }
    for (size_t k = 0; k < r.metric_names.size() && k < rec.metrics.size(); ++k)
      e[r.metric_names[k]] = rec.metrics[k];
    if (!r.modes.empty()) {
      nlohmann::json first = nlohmann::json::object();
      for (size_t k = 0; k < r.modes.size() && k < rec.first_step_in_mode.size(); ++k) {
        const int step = rec.first_step_in_mode[k];
        first[r.modes[k]] = step < 0 ? nlohmann::json(nullptr) : nlohmann::json(step);
      }
      e["first_step_in_mode"] = first;
      e["final_mode"] = r.modes[static_cast<size_t>(rec.final_mode)];
    }
    if (rec.end_cause >= 0 && static_cast<size_t>(rec.end_cause) < r.end_causes.size())
      e["end_cause"] = r.end_causes[static_cast<size_t>(rec.end_cause)];
    per_episode.push_back(e);
  }
  j["per_episode"] = per_episode;
  return j;
}

void print_eval_table(const rl::EvalResult& r, const std::string& task, uint64_t seed) {
  std::printf("\nEvaluation: %s, %zu episodes, seed %llu (reference terminations %s%s)\n",
              task.c_str(), r.episodes.size(), static_cast<unsigned long long>(seed),
              r.rho_terminations ? "on, as in training" : "off",
              r.sampled_actions ? "; actions sampled as in training" : "");
  std::printf("  %-20s %10s\n", "metric", "value");
  for (size_t k = 0; k < r.metric_names.size(); ++k) {
    if (is_count(r, k)) {
      std::printf("  %-20s %10.2f\n", ("avg " + r.metric_names[k]).c_str(), r.metric_means[k]);
    } else {
      std::printf("  %-20s %9.1f%%\n", r.metric_names[k].c_str(), 100.0 * r.metric_means[k]);
    }
  }
  std::printf("  %-20s %10.2f\n", "mean return", r.mean_return);
  std::printf("  %-20s %10.1f\n", "mean length (steps)", r.mean_length);
  print_end_causes(r);
  print_end_state_table(end_state_groups(r, episode_end_states(r)));
  print_bearing_table(bearing_bins(r, object_start_bearings(r)));
  if (r.modes.empty()) return;
  const Eigen::MatrixXd p = r.transition_probabilities();
  std::printf("\n  mode transitions (row: from, column: to; fraction of all %.0f steps)\n  %-12s",
              r.transition_counts.sum(), "");
  for (const auto& m : r.modes) std::printf(" %12s", m.c_str());
  std::printf("\n");
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    std::printf("  %-12s", r.modes[static_cast<size_t>(i)].c_str());
    for (Eigen::Index k = 0; k < p.cols(); ++k) std::printf(" %12.4f", p(i, k));
    std::printf("\n");
  }
  std::printf("\n  %-12s %12s %12s %12s %12s\n", "mode", "entered", "first step", "steps after",
              "ended in");
  const auto me = r.mode_entries();
  for (size_t k = 0; k < r.modes.size(); ++k) {
    const double share =
        r.episodes.empty() ? 0.0 : 100.0 * me[k].episodes / static_cast<double>(r.episodes.size());
    const double ended =
        r.episodes.empty() ? 0.0 : 100.0 * me[k].ended_in / static_cast<double>(r.episodes.size());
    std::printf("  %-12s %11.1f%% %12.1f %12.1f %11.1f%%\n", r.modes[k].c_str(), share,
                me[k].first_step, me[k].steps_after, ended);
  }
}

}  // namespace ogmp::app
