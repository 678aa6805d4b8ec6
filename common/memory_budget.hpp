#pragma once
// Refuses an allocation that cannot fit before it is attempted: oversized networks, env
// counts or rollouts otherwise end in std::bad_alloc (or the OOM killer) with no key named.
#include <cstdint>
#include <string>

namespace ogmp {

// Physical memory of this machine in bytes ($OGMP_MEMORY_BYTES overrides it, for tests).
uint64_t physical_memory_bytes();

// Throws ogmp::Error "<what> needs about X GiB (<detail>), more than this machine's Y GiB of
// memory" when `bytes` exceeds the physical memory. `bytes` is a double so that products of
// large counts cannot overflow before the comparison.
void check_memory_estimate(double bytes, const std::string& what, const std::string& detail);

}  // namespace ogmp
