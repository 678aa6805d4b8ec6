#include "common/rng.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "common/bytes.hpp"
#include "common/rng_states.hpp"

using ogmp::Rng;
using ogmp::StreamFamily;

TEST_CASE("rng streams are reproducible and independent", "[rng]") {
  Rng a = Rng::stream(7, StreamFamily::kEnvReset, 3);
  Rng b = Rng::stream(7, StreamFamily::kEnvReset, 3);
  Rng c = Rng::stream(7, StreamFamily::kEnvReset, 4);
  Rng d = Rng::stream(7, StreamFamily::kActionNoise, 3);
  int same_c = 0, same_d = 0;
  for (int i = 0; i < 100; ++i) {
    const uint32_t x = a.next_u32();
    REQUIRE(x == b.next_u32());
    same_c += x == c.next_u32();
    same_d += x == d.next_u32();
  }
  CHECK(same_c < 2);
  CHECK(same_d < 2);
}

TEST_CASE("rng moments are right", "[rng]") {
  Rng r(1, 2);
  double sum = 0, sum2 = 0, usum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
    usum += r.uniform();
  }
  CHECK(sum / n == Approx(0.0).margin(0.01));
  CHECK(sum2 / n == Approx(1.0).epsilon(0.01));
  CHECK(usum / n == Approx(0.5).epsilon(0.01));
}

TEST_CASE("rng state restores exactly", "[rng]") {
  Rng r(5, 6);
  r.next_u32();
  Rng copy;
  copy.restore(r.state(), r.increment());
  CHECK(copy.next_u32() == r.next_u32());
}

TEST_CASE("random streams pack as [state, increment] per stream and restore exactly", "[rng]") {
  std::vector<Rng> rngs{Rng(5, 6), Rng::stream(7, StreamFamily::kEnvReset, 3), Rng(1, 2)};
  for (Rng& r : rngs) r.next_u32();
  const ogmp::RngStates packed = ogmp::pack_rngs(rngs);
  REQUIRE(packed.size() == 6);
  for (size_t i = 0; i < rngs.size(); ++i) {
    CHECK(packed[Eigen::Index(2 * i)] == rngs[i].state());
    CHECK(packed[Eigen::Index(2 * i + 1)] == rngs[i].increment());
  }
  CHECK(packed[1] == 13);  // Rng(5, 6): increment = (6 << 1) | 1

  // The checkpoint bytes: ByteWriter's length prefix (6 words), then the words in that order,
  // the layout every checkpoint so far was written in.
  const std::string bytes = ogmp::ByteWriter().array(packed).str();
  std::vector<uint64_t> expected{6};
  for (const Rng& r : rngs) {
    expected.push_back(r.state());
    expected.push_back(r.increment());
  }
  REQUIRE(bytes.size() == expected.size() * sizeof(uint64_t));
  CHECK(std::memcmp(bytes.data(), expected.data(), bytes.size()) == 0);

  std::vector<Rng> restored(3);
  ogmp::unpack_rngs(packed, restored);
  for (size_t i = 0; i < rngs.size(); ++i) CHECK(restored[i].next_u32() == rngs[i].next_u32());

  // A segment (one rank's share of a whole run's array) restores the streams it covers.
  std::vector<Rng> share(1);
  ogmp::unpack_rngs(packed.segment(2, 2), share);
  CHECK(share[0].state() == packed[2]);
  CHECK(share[0].increment() == packed[3]);

  std::vector<Rng> wrong(2);
  CHECK_THROWS_WITH(ogmp::unpack_rngs(packed, wrong),
                    "random streams: 6 saved words for 2 streams (2 per stream expected)");
}
