#include "rl/linear.hpp"

#include <cmath>

#include "rl/gemm_blocking.hpp"

namespace ogmp::rl {

using ConstMap = Eigen::Map<const Eigen::MatrixXf>;
using Map = Eigen::Map<Eigen::MatrixXf>;

Linear::Linear(ParameterSet& params, int in, int out) : in_(in), out_(out) {
  pin_gemm_blocking();
  w_ = params.add(static_cast<Eigen::Index>(in) * out);
  b_ = params.add(out);
}

void Linear::init(float* params, Rng& rng) const {
  const double bound = 1.0 / std::sqrt(static_cast<double>(in_));
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(in_) * out_; ++i) {
    params[w_ + i] = static_cast<float>(rng.uniform(-bound, bound));
  }
  for (int i = 0; i < out_; ++i) params[b_ + i] = static_cast<float>(rng.uniform(-bound, bound));
}

void Linear::forward(const float* params, const MatRef& x, Eigen::MatrixXf& y,
                     const uint16_t* x16) const {
  product(params, x, y, x16);
  y.colwise() += bias(params);
}

void Linear::product(const float* params, const MatRef& x, Eigen::MatrixXf& y,
                     const uint16_t* x16) const {
  const ConstMap w(params + w_, out_, in_);
  y.resize(out_, x.cols());
  set_product(products_, w, x, y, nullptr, x16);
}

void Linear::backward(const float* params, const MatRef& x, const MatRef& dy, float* grad,
                      Eigen::MatrixXf* dx, const uint16_t* x16, const uint16_t* dy16) const {
  Map gw(grad + w_, out_, in_);
  Eigen::Map<Eigen::VectorXf> gb(grad + b_, out_);
  add_product_abt(products_, dy, x, gw, dy16, x16);
  gb += dy.rowwise().sum();
  if (dx != nullptr) {
    const ConstMap w(params + w_, out_, in_);
    dx->resize(in_, dy.cols());
    set_product_atb(products_, w, dy, *dx, nullptr, dy16);
  }
}

}  // namespace ogmp::rl
