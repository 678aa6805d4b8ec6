// f32 -> bf16 rounding (rl/bf16_rounding.hpp) against values worked out by hand, and the
// rounding of a stored matrix block into a reused buffer.
#include "rl/bf16_rounding.hpp"

#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace ogmp::rl;

namespace {
uint16_t bits_of(uint32_t u) {
  return to_bf16(std::bit_cast<float>(u));
}
}  // namespace

TEST_CASE("bf16 rounding: nearest even, NaN stays NaN, infinities and denormals kept",
          "[rl][bf16]") {
  CHECK(to_bf16(1.0f) == 0x3f80);         // exact
  CHECK(to_bf16(-2.0f) == 0xc000);        // exact, sign kept
  CHECK(bits_of(0x3f808000u) == 0x3f80);  // tie, even below: stays
  CHECK(bits_of(0x3f818000u) == 0x3f82);  // tie, odd below: up to even
  CHECK(bits_of(0x3f808001u) == 0x3f81);  // above the tie: up
  CHECK(bits_of(0x3f807fffu) == 0x3f80);  // below the tie: down
  CHECK(bits_of(0x7f7fffffu) == 0x7f80);  // the largest float rounds to infinity
  CHECK(to_bf16(std::numeric_limits<float>::infinity()) == 0x7f80);
  CHECK(to_bf16(-std::numeric_limits<float>::infinity()) == 0xff80);
  CHECK(bits_of(0x00018000u) == 0x0002);  // a denormal tie rounds to even, not to zero
  CHECK(bits_of(0x7f800001u) == 0x7fc0);  // signalling NaN: quiet, not infinity
  CHECK(bits_of(0xffc00000u) == 0xffc0);  // quiet NaN with sign
}

TEST_CASE("bf16 rounding of a matrix block: dense output, a reused buffer only grows",
          "[rl][bf16]") {
  Eigen::MatrixXf big(5, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) big(i, j) = static_cast<float>(1 + i + 10 * j);
  std::vector<uint16_t> out;
  // The top 2 rows of `big`: column stride 5 in, 2 out.
  round_to_bf16(GemmOperand{big.data(), 2, 3, 5, false}, out);
  REQUIRE(out.size() == 6);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 2; ++i) CHECK(out[static_cast<size_t>(j * 2 + i)] == to_bf16(big(i, j)));
  // A smaller operand into the same buffer: written in front, the buffer keeps its size.
  round_to_bf16(GemmOperand{big.data(), 1, 1, 5, false}, out);
  CHECK(out.size() == 6);
  CHECK(out[0] == to_bf16(1.0f));
}
