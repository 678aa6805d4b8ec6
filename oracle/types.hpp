#pragma once
// Batch types shared by the oracles: one entry (or column) per env.
#include <Eigen/Core>
#include <cstdint>

namespace ogmp::oracle {

using Mask = Eigen::Array<uint8_t, Eigen::Dynamic, 1>;  // 1 = selected (N)
using ModeArray = Eigen::ArrayXi;                       // mode index per env (N)

}  // namespace ogmp::oracle
