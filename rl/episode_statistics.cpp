#include "rl/episode_statistics.hpp"

#include <sstream>
#include <string>

namespace ogmp::rl {

EpisodeStatistics::EpisodeStatistics(const EnvSpec& spec, int window)
    : num_metrics_(spec.episode_metrics.size()),
      window_(window),
      running_return_(Eigen::VectorXd::Zero(spec.num_envs)),
      running_length_(Eigen::VectorXi::Zero(spec.num_envs)),
      term_sums_(spec.reward_terms.size(), 0.0) {}

void EpisodeStatistics::begin_iteration() {
  std::fill(term_sums_.begin(), term_sums_.end(), 0.0);
  episodes_this_iteration_ = 0;
}

void EpisodeStatistics::record(const StepBatch& b) {
  const Eigen::Index n = running_return_.size();
  for (Eigen::Index e = 0; e < n; ++e) {
    running_return_[e] += b.reward[e];
    running_length_[e] += 1;
    if (!(b.terminated[e] || b.truncated[e])) continue;
    window_return_.push_back(running_return_[e]);
    window_length_.push_back(running_length_[e]);
    std::vector<double> m(static_cast<size_t>(b.episode_metrics.rows()));
    for (size_t k = 0; k < m.size(); ++k) m[k] = b.episode_metrics(static_cast<Eigen::Index>(k), e);
    window_metrics_.push_back(std::move(m));
    if (static_cast<int>(window_return_.size()) > window_) {
      window_return_.pop_front();
      window_length_.pop_front();
      window_metrics_.pop_front();
    }
    running_return_[e] = 0;
    running_length_[e] = 0;
    ++episodes_this_iteration_;
  }
  for (size_t k = 0; k < term_sums_.size(); ++k) {
    term_sums_[k] += b.reward_terms.row(static_cast<Eigen::Index>(k)).cast<double>().sum();
  }
}

EpisodeSummary EpisodeStatistics::summary(long long steps) const {
  EpisodeSummary s;
  s.episodes_finished = episodes_this_iteration_;
  const double w = static_cast<double>(window_return_.size());
  s.episode_metrics.assign(num_metrics_, 0.0);
  for (size_t i = 0; i < window_return_.size(); ++i) {
    s.mean_return += window_return_[i] / w;
    s.mean_length += window_length_[i] / w;
    for (size_t k = 0; k < s.episode_metrics.size(); ++k)
      s.episode_metrics[k] += window_metrics_[i][k] / w;
  }
  const double samples = static_cast<double>(steps);
  for (double v : term_sums_) s.reward_terms.push_back(v / samples);
  return s;
}

void EpisodeStatistics::save(Checkpoint& ck) const {
  ck.put_array("running_return", running_return_);
  ck.put_array("running_length", running_length_);
  std::ostringstream win;
  win.precision(17);
  for (size_t i = 0; i < window_return_.size(); ++i) {
    win << window_return_[i] << ' ' << window_length_[i];
    for (double v : window_metrics_[i]) win << ' ' << v;
    win << '\n';
  }
  ck.put("episode_window", win.str());
}

void EpisodeStatistics::forget_running_episodes() {
  running_return_.setZero();
  running_length_.setZero();
}

void EpisodeStatistics::load(const Checkpoint& ck) {
  ck.get_array("running_return", running_return_);
  ck.get_array("running_length", running_length_);
  window_return_.clear();
  window_length_.clear();
  window_metrics_.clear();
  std::istringstream win(ck.get("episode_window"));
  std::string line;
  while (std::getline(win, line)) {
    std::istringstream ls(line);
    double ret = 0, len = 0;
    ls >> ret >> len;
    std::vector<double> m(num_metrics_);
    for (double& v : m) ls >> v;
    window_return_.push_back(ret);
    window_length_.push_back(len);
    window_metrics_.push_back(std::move(m));
  }
}

}  // namespace ogmp::rl
