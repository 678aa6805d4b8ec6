#pragma once
// One SIMD packet of floats as a fixed-size Eigen array, for one-pass kernels that must compute
// what Eigen's dynamic-size passes computed (rl/lstm_cell.hpp, rl/mlp.cpp). An expression on
// these arrays evaluates as single packet operations of the same functors (logistic, tanh, exp,
// products) that Eigen applies to the packets of a larger block, so each element gets the same
// arithmetic, provided Eigen computed that element with a packet: Eigen's scalar path for the
// elements before a block's first aligned packet and after its last whole one is another
// implementation (its logistic below -9 and its exp call std::exp). Callers check with
// whole_packets that there were no such elements.
#include <Eigen/Core>
#include <cstdint>

namespace ogmp::rl::lanes {

constexpr int kLanes = Eigen::internal::packet_traits<float>::size;
using Lane = Eigen::Array<float, kLanes, 1>;
using In = Eigen::Map<const Lane>;
using Out = Eigen::Map<Lane>;

// Whether p sits on a packet boundary (Eigen aligns its packets to their own size).
inline bool packet_aligned(const float* p) {
  return reinterpret_cast<std::uintptr_t>(p) % (kLanes * sizeof(float)) == 0;
}

// Whether Eigen's vectorised pass over the n floats from p (a dense block, or one column of a
// strided one) computes all of them with packets: p aligned and n whole packets.
inline bool whole_packets(const float* p, Eigen::Index n) {
  return kLanes > 1 && packet_aligned(p) && n % kLanes == 0;
}

}  // namespace ogmp::rl::lanes
