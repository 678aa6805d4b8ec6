#pragma once
// Running mean / variance observation normaliser (rsl_rl's EmpiricalNormalization):
// y = (x - mean) / (std + eps), statistics merged batch by batch (Chan et al.) in double.
#include <Eigen/Core>

namespace ogmp::rl {

class Normalizer {
 public:
  explicit Normalizer(int dim = 0, float eps = 1e-2f)
      : eps_(eps), mean_(Eigen::VectorXd::Zero(dim)), var_(Eigen::VectorXd::Ones(dim)) {}

  // A batch's own statistics; merging them (in a fixed order: data-parallel ranks merge every
  // block's, in block order) is what update() does with one batch.
  struct Moments {
    double count = 0;
    Eigen::VectorXd mean, var;
  };
  static Moments moments(const Eigen::MatrixXf& batch) {
    Moments m;
    m.count = static_cast<double>(batch.cols());
    if (m.count == 0) return m;
    const Eigen::MatrixXd x = batch.cast<double>();
    m.mean = x.rowwise().mean();
    m.var = (x.colwise() - m.mean).array().square().rowwise().mean();
    return m;
  }

  // Merges the statistics of a batch (dim x B).
  void update(const Eigen::MatrixXf& batch) { merge(moments(batch)); }

  // Chan et al.'s merge of a batch's statistics into the running ones.
  void merge(const Moments& m) {
    const double n = m.count;
    if (n == 0) return;
    const Eigen::VectorXd& batch_mean = m.mean;
    const Eigen::VectorXd& batch_var = m.var;
    const double total = count_ + n;
    const Eigen::VectorXd delta = batch_mean - mean_;
    mean_ += delta * (n / total);
    var_ =
        (var_ * count_ + batch_var * n + delta.array().square().matrix() * (count_ * n / total)) /
        total;
    count_ = total;
    refresh();
  }

  // out = (x - mean) / (std + eps), column by column.
  void normalize(const Eigen::MatrixXf& x, Eigen::MatrixXf& out) const {
    out = (x.colwise() - mean_f_).array().colwise() * inv_std_f_.array();
  }

  int dim() const { return static_cast<int>(mean_.size()); }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& var() const { return var_; }
  double count() const { return count_; }
  // The float constants normalize() applies: out = (x - applied_mean) * applied_inv_std.
  const Eigen::VectorXf& applied_mean() const { return mean_f_; }
  const Eigen::VectorXf& applied_inv_std() const { return inv_std_f_; }
  void restore(const Eigen::VectorXd& mean, const Eigen::VectorXd& var, double count) {
    mean_ = mean;
    var_ = var;
    count_ = count;
    refresh();
  }

 private:
  void refresh() {
    mean_f_ = mean_.cast<float>();
    inv_std_f_ = (1.0 / (var_.array().sqrt() + eps_)).matrix().cast<float>();
  }

  float eps_;
  Eigen::VectorXd mean_, var_;
  double count_ = 0.0;
  Eigen::VectorXf mean_f_ = mean_.cast<float>();
  Eigen::VectorXf inv_std_f_ = Eigen::VectorXf::Constant(mean_.size(), 1.0f / (1.0f + eps_));
};

}  // namespace ogmp::rl
