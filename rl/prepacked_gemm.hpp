#pragma once
// C += op(W) * B for one weight matrix W and many right-hand sides B of the same width: the
// recurrent step of an LSTM runs 32 products with W_hh per sequence. Eigen's GEMM repacks W into
// its panel layout on every call; here W is packed once per sequence and reused. Each product
// then makes the same micro-kernel calls with the same blocking, in the same order, as Eigen's
// `c.noalias() += op(W) * b`, so the results are bitwise Eigen's (tested); only the repeated
// packing is gone.
//
// Shapes for which Eigen would not take its blocked GEMM path (a single row or column, or sizes
// under its coefficient-product threshold) run Eigen's own expression instead.
#include <Eigen/Core>
#include <vector>

namespace ogmp::rl {

class PrepackedGemm {
 public:
  using ConstMap = Eigen::Map<const Eigen::MatrixXf>;

  // Packs op(w) (op = transpose if `transposed`) for products with `cols`-column right sides.
  // `w`'s storage must stay alive and unchanged while the products run.
  void pack(const ConstMap& w, bool transposed, Eigen::Index cols);

  // c += op(W) * b, for b (depth x cols) and c (rows x cols) with unit inner stride.
  template <typename B, typename C>
  void add_product(const B& b, C&& c) const {
    check(b.rows(), b.cols(), c.rows(), c.cols());
    if (!blocked_) {
      const ConstMap w(w_, w_rows_, w_cols_);
      if (transposed_)
        c.noalias() += w.transpose() * b;
      else
        c.noalias() += w * b;
      return;
    }
    blocked_add(b.data(), b.outerStride(), c.data(), c.outerStride());
  }
  // c = op(W) * b.
  template <typename B, typename C>
  void set_product(const B& b, C&& c) const {
    check(b.rows(), b.cols(), c.rows(), c.cols());
    if (!blocked_) {
      const ConstMap w(w_, w_rows_, w_cols_);
      if (transposed_)
        c.noalias() = w.transpose() * b;
      else
        c.noalias() = w * b;
      return;
    }
    c.setZero();  // as Eigen's evalTo does before accumulating
    blocked_add(b.data(), b.outerStride(), c.data(), c.outerStride());
  }

  // Whether the products take the prepacked path (false: forwarded to Eigen).
  bool blocked() const { return blocked_; }

 private:
  void check(Eigen::Index b_rows, Eigen::Index b_cols, Eigen::Index c_rows,
             Eigen::Index c_cols) const;
  void blocked_add(const float* b, Eigen::Index ldb, float* c, Eigen::Index ldc) const;

  const float* w_ = nullptr;
  Eigen::Index w_rows_ = 0, w_cols_ = 0;
  Eigen::Index rows_ = 0, depth_ = 0, cols_ = 0;  // of op(W) * B
  bool transposed_ = false, blocked_ = false;
  Eigen::Index kc_ = 0, mc_ = 0, nc_ = 0;
  std::vector<float, Eigen::aligned_allocator<float>> packed_;  // the lhs panels, one per (i2, k2)
  mutable std::vector<float, Eigen::aligned_allocator<float>> block_b_;
};

}  // namespace ogmp::rl
