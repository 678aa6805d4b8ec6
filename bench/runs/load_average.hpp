#pragma once
// The 1-minute load average (/proc/loadavg), recorded beside every figure: on a shared 2-core
// machine one busy neighbour changes absolute rates, and thread scaling most of all.
#include <fstream>

namespace ogmp::bench {

inline double load_average_1min() {
  std::ifstream in("/proc/loadavg");
  double load = -1;
  in >> load;
  return load;
}

}  // namespace ogmp::bench
