#include "rl/bf16_rounding.hpp"

namespace ogmp::rl {

void round_to_bf16(const GemmOperand& m, std::vector<uint16_t>& out) {
  const auto n = static_cast<size_t>(m.rows * m.cols);
  if (out.size() < n) out.resize(n);
  for (Eigen::Index j = 0; j < m.cols; ++j) {
    const float* col = m.data + j * m.stride;
    uint16_t* o = out.data() + j * m.rows;
    for (Eigen::Index i = 0; i < m.rows; ++i) o[i] = to_bf16(col[i]);
  }
}

}  // namespace ogmp::rl
