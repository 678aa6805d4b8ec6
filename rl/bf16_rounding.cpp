#include "rl/bf16_rounding.hpp"

namespace ogmp::rl {

void round_to_bf16(const GemmOperand& m, uint16_t* out) {
  for (Eigen::Index j = 0; j < m.cols; ++j) {
    const float* col = m.data + j * m.stride;
    uint16_t* o = out + j * m.rows;
    for (Eigen::Index i = 0; i < m.rows; ++i) o[i] = to_bf16(col[i]);
  }
}

void round_to_bf16(const GemmOperand& m, std::vector<uint16_t>& out) {
  const auto n = static_cast<size_t>(m.rows * m.cols);
  if (out.size() < n) out.resize(n);
  round_to_bf16(m, out.data());
}

}  // namespace ogmp::rl
