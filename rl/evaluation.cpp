#include "rl/evaluation.hpp"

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

EvalResult evaluate(VecEnv& env, Policy& policy, uint64_t seed, const StepObserver& observer) {
  const EnvSpec& s = env.spec();
  const int n = s.num_envs;
  env.set_evaluation(true);
  env.reset(seed);
  EvalResult r;
  r.metric_names = s.episode_metrics;
  r.modes = s.mode_names;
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
    policy.act(env.batch().obs, actions);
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
      rec.length += 1;
      rec.ret += b.reward[e];
      if (!s.mode_names.empty()) r.transition_counts(b.mode_from[e], b.mode_to[e]) += 1;
      if (b.terminated[e] || b.truncated[e]) {
        rec.metrics.resize(s.episode_metrics.size());
        for (size_t k = 0; k < rec.metrics.size(); ++k) rec.metrics[k] = b.episode_metrics(static_cast<Eigen::Index>(k), e);
        counted[e] = 0;
        --remaining;
      }
    }
  }
  if (remaining > 0) throw Error("evaluation: " + std::to_string(remaining) + " episodes did not end within the time limit");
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
