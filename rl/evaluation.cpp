#include "rl/evaluation.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace ogmp::rl {

Eigen::MatrixXd EvalResult::transition_probabilities() const {
  const double total = transition_counts.sum();
  return total > 0 ? Eigen::MatrixXd(transition_counts / total) : transition_counts;
}

double EvalResult::metric(const std::string& name) const {
  for (size_t k = 0; k < metric_names.size(); ++k) {
    if (metric_names[k] == name) return metric_means[k];
  }
  throw Error("evaluation has no metric '" + name + "'");
}

int EvalResult::success_metric() const {
  for (size_t k = 0; k < metric_kinds.size(); ++k) {
    if (metric_kinds[k] == MetricKind::kSuccess) return static_cast<int>(k);
  }
  return -1;
}

int EvalResult::trace_row(const std::string& name) const {
  const auto it = std::find(trace_names.begin(), trace_names.end(), name);
  return it == trace_names.end() ? -1 : static_cast<int>(it - trace_names.begin());
}

std::vector<std::vector<double>> EvalResult::trace_values(
    const std::vector<std::string>& names, std::vector<float> EpisodeRecord::*trace) const {
  std::vector<int> rows;
  for (const std::string& name : names) {
    rows.push_back(trace_row(name));
    if (rows.back() < 0) return {};
  }
  std::vector<std::vector<double>> out;
  out.reserve(episodes.size());
  for (const EpisodeRecord& rec : episodes) {
    const std::vector<float>& values = rec.*trace;
    if (values.size() != trace_names.size()) return {};
    std::vector<double>& v = out.emplace_back();
    for (int row : rows) v.push_back(values[static_cast<size_t>(row)]);
  }
  return out;
}

std::vector<EvalResult::ModeEntry> EvalResult::mode_entries() const {
  std::vector<ModeEntry> out(modes.size());
  for (const EpisodeRecord& rec : episodes) {
    if (rec.final_mode >= 0 && static_cast<size_t>(rec.final_mode) < out.size())
      out[static_cast<size_t>(rec.final_mode)].ended_in += 1;
    for (size_t k = 0; k < out.size() && k < rec.first_step_in_mode.size(); ++k) {
      const int first = rec.first_step_in_mode[k];
      if (first < 0) continue;
      out[k].episodes += 1;
      out[k].first_step += first;
      out[k].steps_after += rec.length - first;
    }
  }
  for (ModeEntry& m : out) {
    if (m.episodes == 0) continue;
    m.first_step /= m.episodes;
    m.steps_after /= m.episodes;
  }
  return out;
}

std::vector<int> EvalResult::end_cause_counts() const {
  std::vector<int> out(end_causes.size(), 0);
  for (const EpisodeRecord& rec : episodes) {
    if (rec.end_cause >= 0 && static_cast<size_t>(rec.end_cause) < out.size())
      out[static_cast<size_t>(rec.end_cause)] += 1;
  }
  return out;
}

Eigen::MatrixXi EvalResult::end_causes_by_mode() const {
  if (end_causes.empty() || modes.empty()) return {};
  Eigen::MatrixXi out = Eigen::MatrixXi::Zero(static_cast<Eigen::Index>(end_causes.size()),
                                              static_cast<Eigen::Index>(modes.size()));
  for (const EpisodeRecord& rec : episodes) {
    if (rec.end_cause < 0 || rec.end_cause >= out.rows()) continue;
    if (rec.final_mode < 0 || rec.final_mode >= out.cols()) continue;
    out(rec.end_cause, rec.final_mode) += 1;
  }
  return out;
}

std::vector<double> EvalResult::end_cause_median_lengths() const {
  std::vector<std::vector<int>> lengths(end_causes.size());
  for (const EpisodeRecord& rec : episodes) {
    if (rec.end_cause >= 0 && static_cast<size_t>(rec.end_cause) < lengths.size())
      lengths[static_cast<size_t>(rec.end_cause)].push_back(rec.length);
  }
  std::vector<double> out(end_causes.size(), 0.0);
  for (size_t k = 0; k < lengths.size(); ++k) {
    std::vector<int>& v = lengths[k];
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    const size_t h = v.size() / 2;
    out[k] = v.size() % 2 == 1 ? v[h] : 0.5 * (v[h - 1] + v[h]);
  }
  return out;
}

EvalResult evaluate(VecEnv& env, Policy& policy, uint64_t seed, const StepObserver& observer) {
  PolicyController controller(policy);
  return evaluate(env, controller, seed, observer);
}

EvalResult evaluate(VecEnv& env, Controller& policy, uint64_t seed, const StepObserver& observer) {
  const EnvSpec& s = env.spec();
  const int n = s.num_envs;
  policy.check_env(s, "the evaluated task");
  env.set_evaluation(true);
  env.reset(seed);
  EvalResult r;
  r.metric_names = s.episode_metrics;
  for (size_t k = 0; k < s.episode_metrics.size(); ++k) r.metric_kinds.push_back(s.metric_kind(k));
  r.modes = s.mode_names;
  r.end_causes = s.end_causes;
  r.trace_names = s.trace_names;
  const auto m = static_cast<Eigen::Index>(std::max<size_t>(1, s.mode_names.size()));
  r.transition_counts = Eigen::MatrixXd::Zero(m, m);
  std::vector<EpisodeRecord> records(static_cast<size_t>(n));
  Mask counted = Mask::Ones(n);
  Eigen::MatrixXf actions;
  int remaining = n;
  policy.reset_all();
  Mask ended(n);
  // An episode cannot outlast the time limit; the margin guards against an env that never ends.
  for (int step = 0; remaining > 0 && step <= s.max_episode_steps + 1; ++step) {
    policy.act(env.batch(), actions);
    env.step(actions);
    const StepBatch& b = env.batch();
    // A recurrent policy starts each env's next episode from a zero memory.
    ended = b.terminated.max(b.truncated);
    policy.reset(ended);
    if (observer) observer(b, counted);
    for (int e = 0; e < n; ++e) {
      if (!counted[e]) continue;
      EpisodeRecord& rec = records[static_cast<size_t>(e)];
      rec.env = e;
      if (rec.length == 0 && b.trace.rows() > 0) {
        rec.start_trace.resize(static_cast<size_t>(b.trace.rows()));
        Eigen::Map<Eigen::VectorXf>(rec.start_trace.data(), b.trace.rows()) = b.trace.col(e);
      }
      if (!s.mode_names.empty()) {
        r.transition_counts(b.mode_from[e], b.mode_to[e]) += 1;
        rec.first_step_in_mode.resize(s.mode_names.size(), -1);
        int& from = rec.first_step_in_mode[static_cast<size_t>(b.mode_from[e])];
        if (from < 0) from = rec.length;
        int& to = rec.first_step_in_mode[static_cast<size_t>(b.mode_to[e])];
        if (to < 0) to = rec.length + 1;
        rec.final_mode = b.mode_to[e];
      }
      rec.length += 1;
      rec.ret += b.reward[e];
      if (b.terminated[e] || b.truncated[e]) {
        rec.metrics.resize(s.episode_metrics.size());
        for (size_t k = 0; k < rec.metrics.size(); ++k)
          rec.metrics[k] = b.episode_metrics(static_cast<Eigen::Index>(k), e);
        if (!s.end_causes.empty()) rec.end_cause = b.end_cause[e];
        if (b.trace.rows() > 0) {
          rec.end_trace.resize(static_cast<size_t>(b.trace.rows()));
          Eigen::Map<Eigen::VectorXf>(rec.end_trace.data(), b.trace.rows()) = b.trace.col(e);
        }
        counted[e] = 0;
        --remaining;
      }
    }
  }
  if (remaining > 0)
    throw Error("evaluation: " + std::to_string(remaining) +
                " episodes did not end within the time limit");
  r.metric_means.assign(s.episode_metrics.size(), 0.0);
  for (const auto& rec : records) {
    r.mean_return += rec.ret;
    r.mean_length += rec.length;
    for (size_t k = 0; k < rec.metrics.size(); ++k) r.metric_means[k] += rec.metrics[k];
  }
  r.mean_return /= n;
  r.mean_length /= n;
  for (double& v : r.metric_means) v /= n;
  r.episodes = std::move(records);
  env.set_evaluation(false);
  return r;
}

}  // namespace ogmp::rl
