#pragma once
// A run of random streams as one array, the layout every checkpoint stores them in:
// [state_0, increment_0, state_1, increment_1, ...] (2 uint64 per stream, in stream order).
// Every saver and loader of streams (world pool, envs, runner) goes through these two, so the
// layout is written once.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>

#include "common/error.hpp"
#include "common/rng.hpp"

namespace ogmp {

using RngStates = Eigen::Matrix<uint64_t, Eigen::Dynamic, 1>;

inline RngStates pack_rngs(std::span<const Rng> rngs) {
  RngStates packed(2 * static_cast<Eigen::Index>(rngs.size()));
  for (size_t i = 0; i < rngs.size(); ++i) {
    packed[static_cast<Eigen::Index>(2 * i)] = rngs[i].state();
    packed[static_cast<Eigen::Index>(2 * i + 1)] = rngs[i].increment();
  }
  return packed;
}

// Restores `rngs` from what pack_rngs wrote (a whole array or a segment of one).
inline void unpack_rngs(const Eigen::Ref<const RngStates>& packed, std::span<Rng> rngs) {
  if (packed.size() != 2 * static_cast<Eigen::Index>(rngs.size())) {
    throw Error("random streams: " + std::to_string(packed.size()) + " saved words for " +
                std::to_string(rngs.size()) + " streams (2 per stream expected)");
  }
  for (size_t i = 0; i < rngs.size(); ++i) {
    rngs[i].restore(packed[static_cast<Eigen::Index>(2 * i)],
                    packed[static_cast<Eigen::Index>(2 * i + 1)]);
  }
}

}  // namespace ogmp
