#include "rl/prepacked_gemm.hpp"

#include <algorithm>
#include <string>

#include "common/error.hpp"
#include "rl/gemm_blocking.hpp"

namespace ogmp::rl {
namespace {

namespace ei = Eigen::internal;
using Index = Eigen::Index;
using Traits = ei::gebp_traits<float, float>;
using RhsMapper = ei::const_blas_data_mapper<float, Index, Eigen::ColMajor>;
using ResMapper = ei::blas_data_mapper<float, Index, Eigen::ColMajor, Eigen::Unaligned, 1>;
template <int Order>
using LhsMapper = ei::const_blas_data_mapper<float, Index, Order>;
template <int Order>
using PackLhs = ei::gemm_pack_lhs<float, Index, LhsMapper<Order>, Traits::mr, Traits::LhsProgress,
                                  typename Traits::LhsPacket4Packing, Order>;
using PackRhs = ei::gemm_pack_rhs<float, Index, RhsMapper, Traits::nr, Eigen::ColMajor>;
using Gebp = ei::gebp_kernel<float, float, Index, ResMapper, Traits::mr, Traits::nr, false, false>;

// The lhs panel (i2, k2) of the sequential loop in Eigen's general_matrix_matrix_product::run.
template <int Order>
void pack_panels(const float* w, Index ld, Index rows, Index depth, Index mc, Index kc,
                 float* out) {
  const LhsMapper<Order> lhs(w, ld);
  PackLhs<Order> pack;
  for (Index i2 = 0; i2 < rows; i2 += mc) {
    const Index actual_mc = std::min(i2 + mc, rows) - i2;
    for (Index k2 = 0; k2 < depth; k2 += kc) {
      const Index actual_kc = std::min(k2 + kc, depth) - k2;
      pack(out, lhs.getSubMapper(i2, k2), actual_kc, actual_mc);
      out += kc * mc;
    }
  }
}

}  // namespace

void PrepackedGemm::pack(const ConstMap& w, bool transposed, Index cols) {
  pin_gemm_blocking();  // the blocking below must be the one Eigen's own products use
  w_ = w.data();
  w_rows_ = w.rows();
  w_cols_ = w.cols();
  transposed_ = transposed;
  rows_ = transposed ? w.cols() : w.rows();
  depth_ = transposed ? w.rows() : w.cols();
  cols_ = cols;
  // Eigen's choice in generic_product_impl<..., GemmProduct>: the coefficient-based product for
  // tiny sizes, GEMV for a single row or column, nothing for an empty product, else blocked GEMM.
  const bool lazy = depth_ + rows_ + cols < EIGEN_GEMM_TO_COEFFBASED_THRESHOLD && depth_ > 0;
  blocked_ = !lazy && rows_ > 1 && cols > 1 && depth_ > 0;
  if (!blocked_) return;
  // The blocking Eigen computes for this product (gemm_blocking_space with l3 blocking, 1 thread).
  Index kc = depth_, mc = rows_, nc = cols;
  ei::computeProductBlockingSizes<float, float, 1>(kc, mc, nc, Index(1));
  kc_ = kc;
  mc_ = std::min(rows_, mc);
  nc_ = std::min(cols, nc);
  const Index panels = ((rows_ + mc_ - 1) / mc_) * ((depth_ + kc_ - 1) / kc_);
  packed_.resize(static_cast<size_t>(panels * kc_ * mc_));
  block_b_.resize(static_cast<size_t>(kc_ * nc_));
  if (transposed)
    pack_panels<Eigen::RowMajor>(w_, w_rows_, rows_, depth_, mc_, kc_, packed_.data());
  else
    pack_panels<Eigen::ColMajor>(w_, w_rows_, rows_, depth_, mc_, kc_, packed_.data());
}

void PrepackedGemm::check(Index b_rows, Index b_cols, Index c_rows, Index c_cols) const {
  if (b_rows != depth_ || b_cols != cols_ || c_rows != rows_ || c_cols != cols_) {
    throw Error("prepacked product: packed for (" + std::to_string(rows_) + " x " +
                std::to_string(depth_) + ") * (" + std::to_string(depth_) + " x " +
                std::to_string(cols_) + "), given (" + std::to_string(b_rows) + " x " +
                std::to_string(b_cols) + ") into (" + std::to_string(c_rows) + " x " +
                std::to_string(c_cols) + ")");
  }
}

void PrepackedGemm::blocked_add(const float* b, Index ldb, float* c, Index ldc) const {
  const RhsMapper rhs(b, ldb);
  const ResMapper res(c, ldc, 1);
  PackRhs pack_rhs;
  Gebp gebp;
  // The same loop as Eigen's sequential general_matrix_matrix_product::run, with the lhs panels
  // taken from the pack instead of packed again.
  const bool pack_rhs_once = mc_ != rows_ && kc_ == depth_ && nc_ == cols_;
  const float* panel = packed_.data();
  for (Index i2 = 0; i2 < rows_; i2 += mc_) {
    const Index actual_mc = std::min(i2 + mc_, rows_) - i2;
    for (Index k2 = 0; k2 < depth_; k2 += kc_) {
      const Index actual_kc = std::min(k2 + kc_, depth_) - k2;
      for (Index j2 = 0; j2 < cols_; j2 += nc_) {
        const Index actual_nc = std::min(j2 + nc_, cols_) - j2;
        if (!pack_rhs_once || i2 == 0)
          pack_rhs(block_b_.data(), rhs.getSubMapper(k2, j2), actual_kc, actual_nc);
        gebp(res.getSubMapper(i2, j2), panel, block_b_.data(), actual_mc, actual_kc, actual_nc,
             1.0f);
      }
      panel += kc_ * mc_;
    }
  }
}

}  // namespace ogmp::rl
