#pragma once
// Diagonal Gaussian action distribution with a state-independent log standard deviation.
// log p(a) = -1/2 sum_j z_j^2 - sum_j log(sigma_j) - A/2 log(2 pi),  z = (a - mu) / sigma
// entropy  = sum_j (log(sigma_j) + 1/2 + 1/2 log(2 pi))
#include <Eigen/Core>
#include <cmath>

namespace ogmp::rl {

inline constexpr float kHalfLog2Pi = 0.9189385332046727f;

// Log-probability of each column of `a` (A x B) under N(mu, diag(exp(log_std))^2).
inline void gaussian_log_prob(const Eigen::MatrixXf& a, const Eigen::MatrixXf& mu,
                              const Eigen::VectorXf& log_std, Eigen::VectorXf& out) {
  const Eigen::ArrayXf inv_std = (-log_std.array()).exp();
  const float norm = -log_std.sum() - static_cast<float>(a.rows()) * kHalfLog2Pi;
  out.resize(a.cols());
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const Eigen::ArrayXf z = (a.col(i) - mu.col(i)).array() * inv_std;
    out[i] = -0.5f * z.square().sum() + norm;
  }
}

inline float gaussian_entropy(const Eigen::VectorXf& log_std) {
  return log_std.sum() + static_cast<float>(log_std.size()) * (0.5f + kHalfLog2Pi);
}

// KL(old || new) per sample, summed over action dims (as rsl_rl's adaptive schedule uses it).
inline float gaussian_kl(const Eigen::Ref<const Eigen::VectorXf>& mu_old,
                         const Eigen::VectorXf& log_std_old,
                         const Eigen::Ref<const Eigen::VectorXf>& mu_new,
                         const Eigen::VectorXf& log_std_new) {
  const Eigen::ArrayXf var_old = (2.0f * log_std_old.array()).exp();
  const Eigen::ArrayXf var_new = (2.0f * log_std_new.array()).exp();
  return (log_std_new.array() - log_std_old.array() +
          (var_old + (mu_old - mu_new).array().square()) / (2.0f * var_new) - 0.5f)
      .sum();
}

}  // namespace ogmp::rl
