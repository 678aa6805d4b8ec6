#include "rl/episode_statistics.hpp"

#include <cstring>
#include <sstream>
#include <string>

namespace ogmp::rl {

EpisodeStatistics::EpisodeStatistics(const EnvSpec& spec, int window, const EnvBlocks& blocks,
                                     Communicator* comm)
    : num_metrics_(spec.episode_metrics.size()),
      window_(window),
      blocks_(blocks.total_envs > 0 ? blocks : EnvBlocks::whole(spec.num_envs, spec.num_envs)),
      comm_(comm),
      running_return_(Eigen::VectorXd::Zero(spec.num_envs)),
      running_length_(Eigen::VectorXi::Zero(spec.num_envs)),
      term_sums_(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(spec.reward_terms.size()),
                                       std::max(1, blocks_.local_blocks()))) {}

void EpisodeStatistics::begin_iteration() {
  term_sums_.setZero();
  episodes_this_iteration_ = 0;
  step_ = 0;
}

void EpisodeStatistics::record(const StepBatch& b) {
  const Eigen::Index n = running_return_.size();
  for (Eigen::Index e = 0; e < n; ++e) {
    running_return_[e] += b.reward[e];
    running_length_[e] += 1;
    if (!(b.terminated[e] || b.truncated[e])) continue;
    finished_.push_back(step_);
    finished_.push_back(running_return_[e]);
    finished_.push_back(running_length_[e]);
    for (size_t k = 0; k < num_metrics_; ++k)
      finished_.push_back(b.episode_metrics(static_cast<Eigen::Index>(k), e));
    running_return_[e] = 0;
    running_length_[e] = 0;
  }
  for (int blk = 0; blk < blocks_.local_blocks(); ++blk) {
    for (Eigen::Index k = 0; k < term_sums_.rows(); ++k) {
      term_sums_(k, blk) += b.reward_terms.row(k)
                                .segment(blocks_.block_begin(blk), blocks_.block_size(blk))
                                .cast<double>()
                                .sum();
    }
  }
  ++step_;
}

void EpisodeStatistics::file_finished_episodes() {
  std::vector<std::vector<double>> ranks;
  if (comm_ == nullptr) {
    ranks.push_back(std::move(finished_));
  } else {
    const std::string mine(reinterpret_cast<const char*>(finished_.data()),
                           finished_.size() * sizeof(double));
    for (const std::string& s : comm_->all_gather(mine)) {
      std::vector<double> v(s.size() / sizeof(double));
      std::memcpy(v.data(), s.data(), s.size());
      ranks.push_back(std::move(v));
    }
  }
  finished_.clear();
  // Step by step, ranks in order (= global env order within a step), as one process files them.
  const size_t stride = 3 + num_metrics_;
  std::vector<size_t> next(ranks.size(), 0);
  for (;;) {
    int rank = -1;
    for (size_t r = 0; r < ranks.size(); ++r) {
      if (next[r] >= ranks[r].size()) continue;
      if (rank < 0 ||
          ranks[r][next[r]] < ranks[static_cast<size_t>(rank)][next[static_cast<size_t>(rank)]])
        rank = static_cast<int>(r);
    }
    if (rank < 0) break;
    const double* ep = ranks[static_cast<size_t>(rank)].data() + next[static_cast<size_t>(rank)];
    next[static_cast<size_t>(rank)] += stride;
    window_return_.push_back(ep[1]);
    window_length_.push_back(ep[2]);
    window_metrics_.emplace_back(ep + 3, ep + stride);
    if (static_cast<int>(window_return_.size()) > window_) {
      window_return_.pop_front();
      window_length_.pop_front();
      window_metrics_.pop_front();
    }
    ++episodes_this_iteration_;
  }
}

EpisodeSummary EpisodeStatistics::summary(long long steps) {
  file_finished_episodes();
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
  Eigen::VectorXd terms;
  if (comm_ != nullptr) {
    comm_->ordered_sum(term_sums_, terms);
  } else {
    SingleProcess::sum_columns(term_sums_, terms);
  }
  const double samples = static_cast<double>(steps);
  for (Eigen::Index k = 0; k < terms.size(); ++k) s.reward_terms.push_back(terms[k] / samples);
  return s;
}

void EpisodeStatistics::save(Checkpoint& ck) {
  ck.put_array("running_return", running_return_);
  ck.put_array("running_length", running_length_);
  save_window(ck);
}

void EpisodeStatistics::save_window(Checkpoint& ck) {
  file_finished_episodes();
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
  load_window(ck);
}

void EpisodeStatistics::load_window(const Checkpoint& ck) {
  window_return_.clear();
  window_length_.clear();
  window_metrics_.clear();
  finished_.clear();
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
