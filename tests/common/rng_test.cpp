#include "common/rng.hpp"

#include <catch2/catch.hpp>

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
