#pragma once
// Deterministic random streams. Every draw in ogmp comes from a stream seeded from
// (seed, component, index), so results never depend on thread count or scheduling.
// PCG32 (O'Neill 2014): small state, good statistics, trivially serialisable.
#include <cmath>
#include <cstdint>

namespace ogmp {

// Components get distinct stream families so that, e.g., env 3's reset stream and
// env 3's action-noise stream are unrelated.
enum class StreamFamily : uint64_t {
  kEnvReset = 1,
  kActionNoise = 2,
  kMinibatch = 3,
  kNetworkInit = 4,
  kEngine = 5,
};

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class Rng {
 public:
  Rng() : Rng(0, 0) {}
  Rng(uint64_t seed, uint64_t sequence) { reseed(seed, sequence); }

  // The stream for (seed, family, index).
  static Rng stream(uint64_t seed, StreamFamily family, uint64_t index) {
    const uint64_t s = splitmix64(seed ^ splitmix64(static_cast<uint64_t>(family) << 32));
    return Rng(splitmix64(s ^ index), splitmix64(s + index * 0x632be59bd9b4e019ULL));
  }

  void reseed(uint64_t seed, uint64_t sequence) {
    state_ = 0;
    inc_ = (sequence << 1u) | 1u;
    next_u32();
    state_ += seed;
    next_u32();
  }

  uint32_t next_u32() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31));
  }

  // Uniform in [0, 1) with 24 random bits (exact in float).
  float uniform() { return static_cast<float>(next_u32() >> 8) * (1.0f / 16777216.0f); }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(next_u32()) * (1.0 / 4294967296.0);
    return lo + (hi - lo) * u;
  }
  // Uniform integer in [0, n).
  uint32_t below(uint32_t n) {
    return static_cast<uint32_t>((static_cast<uint64_t>(next_u32()) * n) >> 32);
  }

  // Standard normal by Box-Muller; written out so the value is the same on every platform.
  float normal() {
    const double u1 = (static_cast<double>(next_u32()) + 1.0) * (1.0 / 4294967297.0);
    const double u2 = static_cast<double>(next_u32()) * (1.0 / 4294967296.0);
    return static_cast<float>(std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2));
  }

  uint64_t state() const { return state_; }
  uint64_t increment() const { return inc_; }
  void restore(uint64_t state, uint64_t increment) {
    state_ = state;
    inc_ = increment;
  }

 private:
  uint64_t state_ = 0;
  uint64_t inc_ = 1;
};

}  // namespace ogmp
