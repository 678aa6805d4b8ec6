#pragma once
// Runs f(e) for every env e in [0, n) across threads, in fixed chunks of `chunk` envs. Each env
// is touched by exactly one thread and only writes its own slots, so the results do not depend
// on the thread count.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace ogmp::tasks {

template <typename F>
void for_each_env(int n, int chunk, F&& f) {
  tbb::parallel_for(
      tbb::blocked_range<int>(0, n, chunk),
      [&](const tbb::blocked_range<int>& r) {
        for (int e = r.begin(); e < r.end(); ++e) f(e);
      },
      tbb::simple_partitioner());
}

}  // namespace ogmp::tasks
