#pragma once
// Adam (Kingma & Ba 2015) on a flat parameter vector, as torch.optim.Adam computes it.
#include <Eigen/Core>
#include <cmath>

namespace ogmp::rl {

class Adam {
 public:
  explicit Adam(Eigen::Index size, float beta1 = 0.9f, float beta2 = 0.999f, float eps = 1e-8f)
      : beta1_(beta1),
        beta2_(beta2),
        eps_(eps),
        m_(Eigen::VectorXf::Zero(size)),
        v_(Eigen::VectorXf::Zero(size)) {}

  void step(Eigen::VectorXf& params, const Eigen::VectorXf& grad, float lr) {
    ++t_;
    m_ = beta1_ * m_ + (1.0f - beta1_) * grad;
    v_ = beta2_ * v_ + (1.0f - beta2_) * grad.cwiseProduct(grad);
    const float bc1 = 1.0f - std::pow(beta1_, static_cast<float>(t_));
    const float bc2 = 1.0f - std::pow(beta2_, static_cast<float>(t_));
    const float step_size = lr / bc1;
    const float sqrt_bc2 = std::sqrt(bc2);
    params.array() -= step_size * m_.array() / (v_.array().sqrt() / sqrt_bc2 + eps_);
  }

  Eigen::VectorXf& first_moment() { return m_; }
  Eigen::VectorXf& second_moment() { return v_; }
  long long& steps() { return t_; }

 private:
  float beta1_, beta2_, eps_;
  Eigen::VectorXf m_, v_;
  long long t_ = 0;
};

// Scales grad so its global L2 norm is at most max_norm; returns the norm before clipping.
template <typename Vector>
float clip_grad_norm(Vector&& grad, float max_norm) {
  const float norm = grad.norm();
  if (norm > max_norm) grad *= max_norm / (norm + 1e-6f);
  return norm;
}

}  // namespace ogmp::rl
