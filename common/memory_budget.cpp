#include "common/memory_budget.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "common/error.hpp"

namespace ogmp {
namespace {

std::string gib(double bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", bytes / double(1ull << 30));
  return text;
}

}  // namespace

uint64_t physical_memory_bytes() {
  if (const char* env = std::getenv("OGMP_MEMORY_BYTES"); env != nullptr && *env != '\0') {
    return std::strtoull(env, nullptr, 10);
  }
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return UINT64_MAX;  // unknown: refuse nothing
  return static_cast<uint64_t>(pages) * static_cast<uint64_t>(page);
}

void check_memory_estimate(double bytes, const std::string& what, const std::string& detail) {
  const double have = static_cast<double>(physical_memory_bytes());
  if (!(bytes <= have)) {
    throw Error(what + " needs about " + gib(bytes) + " GiB (" + detail +
                "), more than this machine's " + gib(have) + " GiB of memory");
  }
}

}  // namespace ogmp
