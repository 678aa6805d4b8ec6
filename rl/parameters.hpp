#pragma once
// All trainable parameters of a network live in one flat float buffer. Layers keep offsets
// into it, so Adam, gradient clipping, checkpoints and per-thread gradient buffers all work
// on plain vectors of the same size.
#include <Eigen/Core>

namespace ogmp::rl {

class ParameterSet {
 public:
  // Reserves `count` parameters; returns their offset.
  Eigen::Index add(Eigen::Index count) {
    const Eigen::Index offset = size_;
    size_ += count;
    values_.conservativeResize(size_);
    values_.tail(count).setZero();
    return offset;
  }
  Eigen::Index size() const { return size_; }
  Eigen::VectorXf& values() { return values_; }
  const Eigen::VectorXf& values() const { return values_; }
  float* data() { return values_.data(); }
  const float* data() const { return values_.data(); }

 private:
  Eigen::Index size_ = 0;
  Eigen::VectorXf values_;
};

}  // namespace ogmp::rl
