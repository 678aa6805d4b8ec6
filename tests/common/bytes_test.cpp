// ByteWriter / ByteReader round trips, empty runs included (an empty vector's data() may be
// null: reading into it must not pass null to memcpy, which UBSan reports in CI's asan step).
#include "common/bytes.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "common/error.hpp"

using namespace ogmp;
using Catch::Matchers::Contains;

TEST_CASE("bytes round-trip values, vectors and arrays, empty ones included", "[common][bytes]") {
  const std::vector<int> ints{3, -1, 7};
  const std::vector<int> no_ints;
  Eigen::VectorXf floats(2);
  floats << 0.5f, -2.0f;
  const Eigen::VectorXf no_floats;
  ByteWriter w;
  w.value(uint32_t{42}).vector(ints).vector(no_ints).array(floats).array(no_floats).bytes("");
  const std::string bytes = std::move(w).str();
  // 4 + (8 + 12) + 8 + (8 + 8) + 8 + 8: each run carries its 8-byte length.
  CHECK(bytes.size() == 64);

  ByteReader r(bytes, "state");
  uint32_t v = 0;
  std::vector<int> ints_back{9};  // not empty: the reader must shrink it to nothing, too
  std::vector<int> no_ints_back;
  Eigen::VectorXf floats_back(2);
  Eigen::VectorXf no_floats_back;
  std::string_view b = "x";
  r.value(v).vector(ints_back, 10).vector(no_ints_back, 10).array(floats_back);
  r.array(no_floats_back).bytes(b);
  CHECK(r.done());
  CHECK(v == 42);
  CHECK(ints_back == ints);
  CHECK(no_ints_back.empty());
  CHECK(floats_back(0) == 0.5f);
  CHECK(floats_back(1) == -2.0f);
  CHECK(no_floats_back.size() == 0);
  CHECK(b.empty());
}

TEST_CASE("bytes refuse a truncated state and an oversized run, naming the state",
          "[common][bytes]") {
  ByteWriter w;
  w.vector(std::vector<int>{1, 2, 3});
  const std::string bytes = std::move(w).str();
  std::vector<int> back;
  ByteReader short_reader(std::string_view(bytes).substr(0, bytes.size() - 1), "pool state");
  CHECK_THROWS_WITH(short_reader.vector(back, 10),
                    Contains("pool state: saved state is truncated"));
  ByteReader small_limit(bytes, "pool state");
  CHECK_THROWS_WITH(small_limit.vector(back, 2),
                    Contains("pool state: saved run of 3 entries, at most 2 expected"));
}
